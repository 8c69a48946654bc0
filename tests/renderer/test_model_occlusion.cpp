// Contact lighting from a model (issue 22, USE_MODEL_OCCLUSION): the ground occlusion map baked by
// rays against the model's BVH (render/ground_occlusion.h). Checked against geometry and the reference:
//  - the baked map of a sphere mesh (R = 0.5, centre h = 0.8 above the ground) against R^2 h / d^3;
//  - the real-time ground with the term on / off against 1 - the CPU twin's look-up (white furnace);
//  - the real-time ground against the reference's ground (which traces the model's triangles), for the
//    sphere mesh and for a box resting on the ground, RMS of the relative difference printed and bounded;
//  - the key: the plane's program reads the map only with contact occlusion and a model shown.
#include "render/aov_image.h"
#include "render/ground_occlusion.h"
#include "render/ray_scene.h"
#include "render/reference_renderer.h"
#include "support/headless_renderer.h"
#include "support/test_environments.h"
#include "support/test_scenes.h"
#include "support/test_support.h"

#include <QTest>

#include <algorithm>
#include <cmath>
#include <functional>

using namespace lookbench;
using namespace lookbench::test;

namespace {
constexpr int kSize = 64;
constexpr float kRadius = 0.5f, kHeight = 0.8f;
const glm::vec3 kCentre(0.0f, kHeight, 0.0f);

// The stage of sphereOnGround() with a model instead of the preview sphere (furnace-ready ground).
SceneDescription modelScene(bool contact)
{
    SceneDescription s = sphereOnGround(kRadius, kHeight);
    s.objects.showSphere = false;
    s.objects.showModel = true;
    s.options.multiScatter = false;
    s.options.contactOcclusion = contact;
    s.material.ior = 1.0f;
    return s;
}

render::GroundOcclusionInputs inputsOf(const SceneDescription& s, const ModelData& model)
{
    return {&model, s.objects.modelTransform, s.objects.planeTransform, {}};
}

struct GroundPixel {
    int index;
    glm::vec3 p;
};

std::vector<GroundPixel> groundPixels(const SceneDescription& scene, const ModelData& model,
                                      const std::function<bool(const glm::vec3&)>& keep)
{
    const auto pos =
        render::renderAov(scene, render::RayScene(scene, &model), render::AovKind::Position, kSize, kSize);
    std::vector<GroundPixel> out;
    for (int i = 0; i < kSize * kSize; ++i) {
        const glm::vec3 p(pos[size_t(i) * 4], pos[size_t(i) * 4 + 1], pos[size_t(i) * 4 + 2]);
        if (pos[size_t(i) * 4 + 3] == 0.0f || std::abs(p.y) > 1e-4f || !keep(p))
            continue;
        out.push_back({i, p});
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

class ModelOcclusionTest : public QObject {
    Q_OBJECT
    std::unique_ptr<HeadlessContext> m_context;

private slots:
    void initTestCase() { m_context = requireContext(); }

    // The map of a 2048-facet sphere against the exact sphere's R^2 h / d^3, in 8 bins of d in
    // [0.8, 2.4): each bin's mean within 0.006 (the facets hide 0.3 % less; 256 rays a texel).
    void bakedMapFollowsTheSphereFormula()
    {
        const auto model = sphereMeshModel(kRadius, kCentre);
        const SceneDescription s = modelScene(true);
        const render::GroundOcclusionMap map = render::bakeGroundOcclusion(inputsOf(s, *model));
        QCOMPARE(map.size, 64);
        double sum[8] = {}, formula[8] = {};
        int count[8] = {};
        double worstTexel = 0.0;
        for (int i = 0; i < 200; ++i)
            for (int j = 0; j < 200; ++j) {
                const glm::vec3 p(-2.4f + 4.8f * (float(i) + 0.5f) / 200.0f, 0.0f, -2.4f + 4.8f * (float(j) + 0.5f) / 200.0f);
                const double d = glm::length(glm::dvec3(p) - glm::dvec3(kCentre));
                const int bin = int((d - 0.8) / 0.2);
                if (bin < 0 || bin >= 8)
                    continue;
                const double baked = render::sampleGroundOcclusion(map, p), exact = 0.25 * 0.8 / (d * d * d);
                sum[bin] += baked;
                formula[bin] += exact;
                ++count[bin];
                worstTexel = std::max(worstTexel, std::abs(baked - exact));
            }
        double worstBin = 0.0;
        for (int b = 0; b < 8; ++b) {
            QVERIFY(count[b] > 100);
            worstBin = std::max(worstBin, std::abs(sum[b] - formula[b]) / count[b]);
        }
        qInfo("baked map vs R^2 h / d^3: worst bin %.4f, worst point %.4f", worstBin, worstTexel);
        QVERIFY(worstBin < 0.006);
        QVERIFY(worstTexel < 0.05);
        // Far outside the map and below nothing: 0; finite everywhere.
        QCOMPARE(render::sampleGroundOcclusion(map, glm::vec3(50.0f, 0.0f, 0.0f)), 0.0f);
        for (float v : map.occlusion)
            QVERIFY(std::isfinite(v) && v >= 0.0f && v <= 1.0f);
    }

    // No triangles above the plane's front side: no map; an empty model: no map.
    void nothingAboveThePlaneBakesNothing()
    {
        const auto below = sphereMeshModel(kRadius, glm::vec3(0.0f, -2.0f, 0.0f));
        QVERIFY(render::bakeGroundOcclusion(inputsOf(modelScene(true), *below)).empty());
        ModelData empty;
        QVERIFY(render::bakeGroundOcclusion(inputsOf(modelScene(true), empty)).empty());
        QCOMPARE(render::sampleGroundOcclusion(render::GroundOcclusionMap{}, glm::vec3(0.0f)), 0.0f);
    }

    // The model's transform applied to rays in model space (the BVH kept across poses) gives the map
    // of the same geometry placed in the model itself: a unit sphere scaled by 0.5 and lifted by 0.8,
    // against the R = 0.5 sphere modelled at h = 0.8: mean |difference| over the ground under 0.002
    // (the same strata, so rounding only). A second pose with the same baker equals a fresh baker's.
    void poseMovesRaysNotTheBvh()
    {
        const auto placed = sphereMeshModel(kRadius, kCentre);
        const auto unit = sphereMeshModel(1.0f, glm::vec3(0.0f));
        render::GroundOcclusionInputs a = inputsOf(modelScene(true), *placed), b = inputsOf(modelScene(true), *unit);
        b.modelTransform.scale = glm::vec3(0.5f);
        b.modelTransform.position = kCentre;
        b.modelTransform.rotationDegrees = glm::vec3(20.0f, 40.0f, 0.0f); // a sphere: rotation changes nothing
        render::GroundOcclusionBaker baker;
        const render::GroundOcclusionMap ma = render::bakeGroundOcclusion(a), mb = baker.bake(b);
        double diff = 0.0;
        int n = 0;
        for (int i = 0; i < 100; ++i)
            for (int j = 0; j < 100; ++j) {
                const glm::vec3 p(-2.0f + 4.0f * float(i) / 99.0f, 0.0f, -2.0f + 4.0f * float(j) / 99.0f);
                diff += std::abs(render::sampleGroundOcclusion(ma, p) - render::sampleGroundOcclusion(mb, p));
                ++n;
            }
        qInfo("transformed unit sphere vs modelled sphere: mean |difference| %.5f", diff / n);
        QVERIFY(diff / n < 0.002);
        // Moved on the same baker: as a fresh baker bakes it, texel for texel.
        b.modelTransform.position.x += 0.7f;
        const render::GroundOcclusionMap again = baker.bake(b), fresh = render::bakeGroundOcclusion(b);
        QVERIFY(again.occlusion == fresh.occlusion);
        QVERIFY(again.uvFromWorld == fresh.uvFromWorld);
        // Degenerate poses bake nothing (the shader then reads 0 everywhere).
        b.modelTransform.scale = glm::vec3(0.0f);
        QVERIFY(baker.bake(b).empty());
        b.modelTransform.scale = glm::vec3(std::nanf(""));
        QVERIFY(baker.bake(b).empty());
        render::GroundOcclusionInputs flat = a;
        flat.planeTransform.scale = glm::vec3(0.0f);
        QVERIFY(baker.bake(flat).empty());
    }

    // White furnace: per ground pixel, on / off equals 1 - the CPU look-up of the same map within 2e-3
    // (half floats, the map in R16F).
    void gpuLookupMatchesTheCpuTwin()
    {
        HeadlessRenderer h(makeConstantEnvironment(glm::vec3(1.0f)));
        const auto model = sphereMeshModel(kRadius, kCentre);
        h.renderer.setModel(model);
        const SceneDescription on = modelScene(true), off = modelScene(false);
        const HdrFrame a = h.renderHdr(on, kSize, kSize), b = h.renderHdr(off, kSize, kSize);
        QVERIFY(h.renderer.lastFrame().shaderKey.find("USE_MODEL_OCCLUSION") == std::string::npos);
        const render::GroundOcclusionMap map = render::bakeGroundOcclusion(inputsOf(on, *model));
        const auto ground = groundPixels(on, *model, [](const glm::vec3&) { return true; });
        QVERIFY(ground.size() > 1500);
        double worst = 0.0;
        for (const GroundPixel& g : ground) {
            const double ratio = double(a.rgb[size_t(g.index) * 3 + 1]) / b.rgb[size_t(g.index) * 3 + 1];
            worst = std::max(worst, std::abs(ratio - (1.0 - render::sampleGroundOcclusion(map, g.p))));
        }
        qInfo("furnace: on / off against 1 - the CPU look-up: worst %.5f over %zu ground pixels", worst, ground.size());
        QVERIFY(worst < 2e-3);
    }

    // The real-time ground against the reference ground (512 spp, the model's triangles traced) near
    // the model: the sphere mesh within d < 1.6 of its centre, and a 0.8 x 0.6 x 0.8 box resting on the
    // ground within 1.2 of its axis. Measured (llvmpipe): see docs/shadows-and-reference.md.
    void realtimeGroundAgainstTheReference()
    {
        HeadlessRenderer h(makeConstantEnvironment(glm::vec3(1.0f)));
        struct Case {
            const char* name;
            std::shared_ptr<ModelData> model;
            std::function<bool(const glm::vec3&)> near;
            double bound;
        };
        const Case cases[] = {
            {"sphere mesh", sphereMeshModel(kRadius, kCentre),
             [](const glm::vec3& p) { return glm::length(p - kCentre) < 1.6f; }, 0.03},
            {"box", boxModel(glm::vec3(-0.4f, 0.0f, -0.4f), glm::vec3(0.4f, 0.6f, 0.4f)),
             [](const glm::vec3& p) { return std::hypot(p.x, p.z) < 1.2f; }, 0.05},
        };
        for (const Case& c : cases) {
            h.renderer.setModel(c.model);
            const SceneDescription on = modelScene(true), off = modelScene(false);
            const HdrFrame a = h.renderHdr(on, kSize, kSize), b = h.renderHdr(off, kSize, kSize);
            const auto ground = groundPixels(on, *c.model, c.near);
            QVERIFY(ground.size() > 300);
            const auto reference = referenceFrame(h, off, 512);
            const double with = rmsRelative(ground, a.rgb, reference), without = rmsRelative(ground, b.rgb, reference);
            qInfo("%s: real-time ground (%zu px near it) vs reference, RMS relative %.4f with model occlusion, %.4f "
                  "without",
                  c.name, ground.size(), with, without);
            QVERIFY(with < c.bound);
            QVERIFY(with < 0.5 * without);
        }
    }

    // The plane reads the map only with contact occlusion and a model shown; a new model bakes anew.
    void keyFollowsTheToggleAndTheModel()
    {
        HeadlessRenderer h(makeConstantEnvironment(glm::vec3(1.0f)));
        h.renderer.setDirectDisplay(false);
        SceneDescription s = modelScene(true); // the sphere is hidden: the key shown is the plane's
        h.renderHdr(s, 32, 32);
        QVERIFY(h.renderer.lastFrame().shaderKey.find("USE_MODEL_OCCLUSION") == std::string::npos); // no model
        const auto model = sphereMeshModel(kRadius, kCentre);
        h.renderer.setModel(model);
        h.renderHdr(s, 32, 32);
        QVERIFY(h.renderer.lastFrame().shaderKey.find("USE_MODEL_OCCLUSION") != std::string::npos);
        s.objects.showModel = false;
        h.renderHdr(s, 32, 32);
        QVERIFY(h.renderer.lastFrame().shaderKey.find("USE_MODEL_OCCLUSION") == std::string::npos);
        s.objects.showModel = true;
        s.options.contactOcclusion = false;
        h.renderHdr(s, 32, 32);
        QVERIFY(h.renderer.lastFrame().shaderKey.find("USE_MODEL_OCCLUSION") == std::string::npos);
        // Moving the model moves its occlusion: the ground around its old place brightens (mean over
        // the pixels that show the ground in both frames, 0.8 < d < 1.2 of the old centre).
        s.options.contactOcclusion = true;
        const HdrFrame before = h.renderHdr(s, kSize, kSize);
        SceneDescription away = s;
        away.objects.modelTransform.position = glm::vec3(5.0f, 0.0f, 0.0f);
        const HdrFrame after = h.renderHdr(away, kSize, kSize);
        const auto ring = [](const glm::vec3& p) {
            const float d = glm::length(p - kCentre);
            return d > 0.8f && d < 1.2f;
        };
        const auto was = groundPixels(s, *model, ring);
        const auto now = groundPixels(away, *model, ring);
        double lumBefore = 0.0, lumAfter = 0.0;
        int n = 0;
        for (const GroundPixel& g : was)
            if (std::any_of(now.begin(), now.end(), [&](const GroundPixel& o) { return o.index == g.index; })) {
                lumBefore += green(before.rgb, g.index);
                lumAfter += green(after.rgb, g.index);
                ++n;
            }
        QVERIFY(n > 50);
        qInfo("ground around the model's old place: %.4f -> %.4f after it moved away", lumBefore / n, lumAfter / n);
        QVERIFY(lumAfter / n > lumBefore / n + 0.05);
    }
};

QTEST_MAIN(ModelOcclusionTest)
#include "test_model_occlusion.moc"
