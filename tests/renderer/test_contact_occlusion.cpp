// Contact lighting (issue 22, USE_CONTACT_OCCLUSION): the preview sphere hides R^2 h / d^3 of the
// sky of a ground point at distance d from its centre (h: the centre's height). Checked three ways:
//  - the CPU twin (math/sphere_occlusion.h) against a direct Monte Carlo count of blocked
//    cosine-weighted directions;
//  - the real-time ground with the term on / off against 1 - R^2 h / d^3 (white furnace);
//  - the real-time ground against the reference mode's ground (which traces the sphere), in the
//    furnace and under sunset.exr (a sun HDRI: there the term, an irradiance ratio of a uniform sky,
//    is an approximation), each with the error printed and bounded.
#include "math/sampling.h"
#include "math/sphere_occlusion.h"
#include "render/aov_image.h"
#include "render/ray_scene.h"
#include "render/reference_renderer.h"
#include "support/headless_renderer.h"
#include "support/test_environments.h"
#include "support/test_scenes.h"
#include "support/test_support.h"

#include <QTest>

#include <cmath>
#include <random>

using namespace lookbench;
using namespace lookbench::test;

namespace {
constexpr int kSize = 64;
constexpr float kRadius = 0.5f, kHeight = 0.8f;

SceneDescription groundScene(bool contact)
{
    SceneDescription s = sphereOnGround(kRadius, kHeight);
    s.options.multiScatter = false;
    s.options.contactOcclusion = contact;
    s.material.ior = 1.0f;
    return s;
}

struct GroundPixel {
    int index;
    double d;
};

std::vector<GroundPixel> groundPixels(const SceneDescription& scene, double maxDistance)
{
    const auto pos = render::renderAov(scene, render::RayScene(scene, nullptr), render::AovKind::Position, kSize, kSize);
    std::vector<GroundPixel> out;
    const glm::vec3 c(0.0f, kHeight, 0.0f);
    for (int i = 0; i < kSize * kSize; ++i) {
        const glm::vec3 p(pos[size_t(i) * 4], pos[size_t(i) * 4 + 1], pos[size_t(i) * 4 + 2]);
        if (pos[size_t(i) * 4 + 3] == 0.0f || std::abs(p.y) > 1e-4f)
            continue;
        const double d = glm::length(p - c);
        if (d < maxDistance)
            out.push_back({i, d});
    }
    return out;
}

float green(const std::vector<float>& rgb, int i)
{
    return rgb[size_t(i) * 3 + 1];
}

std::vector<float> referenceFrame(HeadlessRenderer& h, const SceneDescription& scene, int spp)
{
    ReferenceRenderer ref(h.shaders, h.renderer);
    ReferenceSettings settings;
    settings.maxSamplesPerPixel = spp;
    ref.setSettings(settings);
    while (ref.wantsMoreFrames(scene, kSize, kSize))
        ref.render(scene, RenderTarget{0, kSize, kSize});
    return ref.readReferencePixels(nullptr, nullptr);
}

// RMS over the ground pixels of (real-time - reference) / reference.
double rmsRelative(const std::vector<GroundPixel>& ground, const std::vector<float>& realtime,
                   const std::vector<float>& reference)
{
    double sq = 0.0;
    for (const GroundPixel& g : ground) {
        const double r = green(reference, g.index);
        const double e = (green(realtime, g.index) - r) / std::max(r, 1e-4);
        sq += e * e;
    }
    return std::sqrt(sq / double(std::max<size_t>(ground.size(), 1)));
}
} // namespace

class ContactOcclusionTest : public QObject {
    Q_OBJECT
    std::unique_ptr<HeadlessContext> m_context;

private slots:
    void initTestCase() { m_context = requireContext(); }

    // The formula against counting: 200k cosine-distributed directions per point, blocked or not by
    // the sphere (3 sigma of that count is under 3e-3).
    void cpuTwinMatchesCounting()
    {
        std::mt19937 rng(5);
        std::uniform_real_distribution<double> u(0.0, 1.0);
        const glm::dvec3 c(0.0, 0.8, 0.0), n(0.0, 1.0, 0.0);
        for (double x : {0.0, 0.3, 0.7, 1.2, 2.0}) {
            const glm::dvec3 p(x, 0.0, 0.4 * x);
            int blocked = 0;
            constexpr int kRays = 200000;
            for (int i = 0; i < kRays; ++i) {
                const double r = std::sqrt(u(rng)), phi = 2.0 * M_PI * u(rng);
                const glm::dvec3 d(r * std::cos(phi), std::sqrt(std::max(0.0, 1.0 - r * r)), r * std::sin(phi));
                const glm::dvec3 o = p - c;
                const double b = glm::dot(o, d), cc = glm::dot(o, o) - 0.25;
                blocked += b * b - cc >= 0.0 && -b > 0.0;
            }
            const double counted = double(blocked) / kRays, formula = math::sphereOcclusion(p, n, c, 0.5);
            const double d = glm::length(p - c);
            QVERIFY2(std::abs(counted - formula) < 3e-3, qPrintable(QString("x %1: %2 vs %3").arg(x).arg(counted).arg(formula)));
            QVERIFY(std::abs(formula - 0.25 * 0.8 / (d * d * d)) < 1e-12); // R^2 h / d^3 on the ground
        }
        QCOMPARE(math::sphereOcclusion(c + glm::dvec3(0.5, 0, 0), glm::dvec3(1, 0, 0), c, 0.5), 0.0); // its own surface
    }

    // White furnace: on / off is 1 - R^2 h / d^3 per pixel within 2e-3 (half floats), and against the
    // reference (512 spp: its own per-pixel noise is ~1.1 % RMS) the real-time ground is within 3 % RMS
    // with the term and at least twice as far off without it.
    void furnaceGroundMatchesTheFormulaAndTheReference()
    {
        HeadlessRenderer h(makeConstantEnvironment(glm::vec3(1.0f)));
        const SceneDescription on = groundScene(true), off = groundScene(false);
        const HdrFrame a = h.renderHdr(on, kSize, kSize), b = h.renderHdr(off, kSize, kSize);
        const auto ground = groundPixels(on, 3.0);
        QVERIFY(ground.size() > 1000);
        double worst = 0.0;
        for (const GroundPixel& g : ground) {
            const double ratio = double(a.rgb[size_t(g.index) * 3 + 1]) / b.rgb[size_t(g.index) * 3 + 1];
            worst = std::max(worst, std::abs(ratio - (1.0 - 0.25 * 0.8 / (g.d * g.d * g.d))));
        }
        qInfo("furnace: on / off against 1 - R^2 h / d^3: worst %.5f over %zu ground pixels", worst, ground.size());
        QVERIFY(worst < 2e-3);

        const auto reference = referenceFrame(h, off, 512);
        const double with = rmsRelative(ground, a.rgb, reference), without = rmsRelative(ground, b.rgb, reference);
        qInfo("furnace: real-time ground vs reference, RMS relative %.4f with contact occlusion, %.4f without", with,
              without);
        QVERIFY(with < 0.03);
        QVERIFY(without > 2.0 * with);
    }

    // The coat and the sheen lose the same share of the sky as the base: with the base black (F0 =
    // F90 = 0), a coated, sheened ground's on / off ratio is still 1 - R^2 h / d^3.
    void layeredLobesAreOccludedAlike()
    {
        HeadlessRenderer h(makeConstantEnvironment(glm::vec3(1.0f)));
        SceneDescription on = groundScene(true);
        on.material.baseColor = glm::vec3(0.0f);
        on.material.specular = 0.0f;
        on.material.clearcoat = 1.0f;
        on.material.clearcoatRoughness = 0.5f;
        on.material.sheenColor = glm::vec3(1.0f);
        on.material.sheenRoughness = 0.5f;
        SceneDescription off = on;
        off.options.contactOcclusion = false;
        const HdrFrame a = h.renderHdr(on, kSize, kSize), b = h.renderHdr(off, kSize, kSize);
        const auto ground = groundPixels(on, 3.0);
        QVERIFY(ground.size() > 1000);
        double worst = 0.0;
        for (const GroundPixel& g : ground) {
            const double lit = b.rgb[size_t(g.index) * 3 + 1];
            QVERIFY(lit > 1e-3);
            const double ratio = double(a.rgb[size_t(g.index) * 3 + 1]) / lit;
            worst = std::max(worst, std::abs(ratio - (1.0 - 0.25 * 0.8 / (g.d * g.d * g.d))));
        }
        qInfo("coat and sheen: on / off against 1 - R^2 h / d^3: worst %.5f", worst);
        QVERIFY(worst < 2e-3);
    }

    // sunset.exr: the term assumes a uniform sky; its error against the reference near the sphere
    // (d < 1.6) is measured: under 8 % RMS, and well below no occlusion's.
    void sunsetGroundAgainstTheReference()
    {
        HeadlessRenderer h;
        h.renderer.setEnvironment(bakeShippedHdri(h.shaders, "sunset.exr", BakeSettings{}));
        const SceneDescription on = groundScene(true), off = groundScene(false);
        const HdrFrame a = h.renderHdr(on, kSize, kSize), b = h.renderHdr(off, kSize, kSize);
        const auto ground = groundPixels(on, 1.6);
        QVERIFY(ground.size() > 300);
        const auto reference = referenceFrame(h, off, 256);
        const double with = rmsRelative(ground, a.rgb, reference), without = rmsRelative(ground, b.rgb, reference);
        qInfo("sunset: real-time ground (d < 1.6) vs reference, RMS relative %.4f with contact occlusion, %.4f without",
              with, without);
        QVERIFY(with < 0.08);             // measured 0.055 (0.133 without)
        QVERIFY(with < 0.6 * without);
    }
};

QTEST_MAIN(ContactOcclusionTest)
#include "test_contact_occlusion.moc"
