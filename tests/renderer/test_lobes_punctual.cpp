// The coat and sheen lobes under a point light, GPU against the CPU reference
// (renderer/math/layered_brdf.h): per sphere pixel, the layered pixel must equal the plain pixel
// (rendered by the GPU) times what the lobe leaves below, plus the lobe's CPU BRDF times the light's
// radiance. This checks the GLSL twins (clearcoatBrdfCosine, sheenBrdfCosine, the tables' lookups and
// the stacking) against the C++ ones where nothing else differs.
#include "ibl/brdf_lut.h"
#include "ibl/sheen_lut.h"
#include "math/brdf.h"
#include "math/layered_brdf.h"
#include "scene/camera.h"
#include "support/headless_renderer.h"
#include "support/test_scenes.h"
#include "support/test_support.h"

#include <QTest>

#include <algorithm>
#include <cmath>
#include <optional>

using namespace lookbench;
using namespace lookbench::test;

namespace {
constexpr int kSize = 48;

// The unit sphere's normal and view at a pixel centre (rows from the top), by ray casting.
std::optional<std::pair<glm::dvec3, glm::dvec3>> spherePoint(const SceneDescription& scene, int x, int y,
                                                             glm::dvec3* position)
{
    const glm::mat4 viewProj = projectionMatrix(scene.camera, 1.0f) * viewMatrix(scene.camera);
    const glm::dmat4 inv = glm::inverse(glm::dmat4(viewProj));
    const double ndcX = (x + 0.5) / kSize * 2.0 - 1.0, ndcY = 1.0 - (y + 0.5) / kSize * 2.0;
    const glm::dvec4 a = inv * glm::dvec4(ndcX, ndcY, -1.0, 1.0), b = inv * glm::dvec4(ndcX, ndcY, 1.0, 1.0);
    const glm::dvec3 o = glm::dvec3(a) / a.w, d = glm::normalize(glm::dvec3(b) / b.w - o);
    const double h = glm::dot(o, d), c = glm::dot(o, o) - 1.0, disc = h * h - c;
    if (disc <= 0.0)
        return std::nullopt;
    *position = o + d * (-h - std::sqrt(disc));
    return std::make_pair(glm::normalize(*position), -d);
}

// The GPU's bilinear lookup of the BRDF LUT (RG, texel centres, clamped), on the embedded table.
glm::dvec2 brdfLutAt(double NdotV, double r)
{
    int size = 0;
    const std::vector<float>& t = BrdfLut::table(&size);
    const auto axis = [size](double v, int* i0, int* i1) {
        const double p = std::clamp(v * size - 0.5, 0.0, double(size - 1));
        *i0 = int(std::floor(p));
        *i1 = std::min(*i0 + 1, size - 1);
        return p - *i0;
    };
    int x0, x1, y0, y1;
    const double fx = axis(NdotV, &x0, &x1), fy = axis(r, &y0, &y1);
    const auto at = [&](int x, int y) {
        const size_t i = (size_t(y) * size_t(size) + size_t(x)) * 2;
        return glm::dvec2(t[i], t[i + 1]);
    };
    return (at(x0, y0) * (1 - fx) + at(x1, y0) * fx) * (1 - fy) + (at(x0, y1) * (1 - fx) + at(x1, y1) * fx) * fy;
}

SceneDescription litScene()
{
    SceneDescription s = bareScene();
    s.options.msaaSamples = 1;
    s.options.multiScatter = true;
    s.light.enabled = true;
    s.light.position = glm::vec3(2.0f, 1.5f, 2.5f);
    s.light.color = glm::vec3(1.0f);
    s.light.intensity = 8.0f;
    s.material.baseColor = glm::vec3(0.3f, 0.1f, 0.1f);
    s.material.roughness = 0.5f;
    return s;
}
} // namespace

class LobesPunctualTest : public QObject {
    Q_OBJECT
    std::unique_ptr<HeadlessContext> m_context;

    struct Errors {
        double worst = 0.0; // largest |GPU - expected| / max(expected, 0.05)
        double mean = 0.0;  // mean signed relative error: a wrong term shows as a bias
    };
    // Over sphere pixels with NdotV > 0.2.
    template <typename Expected>
    Errors errors(const SceneDescription& layered, Expected&& expected)
    {
        HeadlessRenderer gpu; // no environment: the light alone
        const HdrFrame plain = gpu.renderHdr(litScene(), kSize, kSize);
        const HdrFrame lobe = gpu.renderHdr(layered, kSize, kSize);
        Errors e;
        int pixels = 0;
        for (int y = 0; y < kSize; ++y)
            for (int x = 0; x < kSize; ++x) {
                glm::dvec3 p;
                const auto nv = spherePoint(layered, x, y, &p);
                if (!nv || glm::dot(nv->first, nv->second) <= 0.2)
                    continue;
                const glm::dvec3 toLight = glm::dvec3(layered.light.position) - p;
                const double d2 = glm::dot(toLight, toLight);
                const glm::dvec3 L = toLight / std::sqrt(d2);
                const double radiance = double(layered.light.intensity) / d2;
                const glm::vec3 base = plain.at(x, y), got = lobe.at(x, y); // both rows from the top
                const glm::dvec3 want = expected(glm::dvec3(base), nv->first, nv->second, L, radiance);
                for (int c = 0; c < 3; ++c) {
                    const double rel = (double(got[c]) - want[c]) / std::max(want[c], 0.05);
                    e.worst = std::max(e.worst, std::abs(rel));
                    e.mean += rel;
                }
                ++pixels;
            }
        if (pixels < 200)
            qFatal("too few sphere pixels: %d", pixels);
        e.mean /= 3.0 * pixels;
        return e;
    }

private slots:
    void initTestCase() { m_context = requireContext(); }

    // Tolerances: worst 3e-2 relative per pixel, mean 3e-3. The CPU takes the analytic sphere's
    // normal and position at the pixel centre, the GPU the tessellated sphere's interpolated ones
    // (a highlight's value moves by ~2 % with it, measured); the RGBA16F frame adds 2^-11. The mean
    // over ~1000 pixels is what a wrong term moves: an F0 or k error biases it by several percent.
    void clearcoatMatchesCpu()
    {
        SceneDescription s = litScene();
        s.material.clearcoat = 0.8f;
        s.material.clearcoatRoughness = 0.3f;
        const double r = 0.3;
        const Errors err = errors(s, [&](glm::dvec3 base, glm::dvec3 N, glm::dvec3 V, glm::dvec3 L, double e) {
            const double NdotV = std::clamp(glm::dot(N, V), 1e-4, 1.0);
            const glm::dvec2 lut = brdfLutAt(NdotV, r);
            const double Ec = brdf::kClearcoatF0 * lut.x + lut.y;
            const double coat = brdf::clearcoatBrdfCosine(r, brdf::smithKDirect(r), N, V, L) * e;
            return base * (1.0 - 0.8 * Ec) + glm::dvec3(0.8 * coat);
        });
        qInfo("clear coat under a point light: worst relative |GPU - CPU| %.2e, mean %+.2e", err.worst, err.mean);
        QVERIFY2(err.worst < 3e-2, qPrintable(QString::number(err.worst)));
        QVERIFY2(std::abs(err.mean) < 3e-3, qPrintable(QString::number(err.mean)));
    }

    void sheenMatchesCpu()
    {
        SceneDescription s = litScene();
        s.material.sheenColor = glm::vec3(1.0f, 0.8f, 0.6f);
        s.material.sheenRoughness = 0.5f;
        int size = 0;
        const std::vector<float>& table = SheenLut::table(&size);
        const Errors err = errors(s, [&](glm::dvec3 base, glm::dvec3 N, glm::dvec3 V, glm::dvec3 L, double e) {
            const double NdotV = std::clamp(glm::dot(N, V), 1e-4, 1.0);
            const double E = brdf::sampleSheenLut(table, size, NdotV, 0.5);
            const glm::dvec3 colour(1.0, 0.8, 0.6);
            const glm::dvec3 sheen = colour * (brdf::sheenBrdfCosine(0.5, N, V, L) * brdf::sheenNormalisation(E) * e);
            return base * (1.0 - 1.0 * std::min(E, 1.0)) + sheen;
        });
        qInfo("sheen under a point light: worst relative |GPU - CPU| %.2e, mean %+.2e", err.worst, err.mean);
        QVERIFY2(err.worst < 3e-2, qPrintable(QString::number(err.worst)));
        QVERIFY2(std::abs(err.mean) < 3e-3, qPrintable(QString::number(err.mean)));
    }
};

QTEST_GUILESS_MAIN(LobesPunctualTest)
#include "test_lobes_punctual.moc"
