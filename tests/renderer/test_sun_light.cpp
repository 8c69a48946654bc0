// The sun split off a HDRI, as the real-time frames draw it (issue 22, docs/hdri-sun.md): the key bits
// (USE_SUN_LIGHT / USE_SUN_SHADOWS only where the maps carry a sun, never in the reference), the GPU
// shading against its C++ twin (math/sun_shading.h) on the sphere's pixels, the environment rotation
// turning the sun, and the directional shadow map against geometry: ground pixels whose ray to the
// sun's centre crosses the sphere are dark, the others lit, and a larger sun widens the penumbra.
#include "ibl/sheen_lut.h"
#include "math/sun_layers.h"
#include "math/sun_shading.h"
#include "render/aov_image.h"
#include "render/ray_scene.h"
#include "scene/camera.h"
#include "support/brdf_lut_lookup.h"
#include "support/headless_renderer.h"
#include "support/surface_pixels.h"
#include "support/test_environments.h"
#include "support/test_scenes.h"
#include "support/test_support.h"

#include <QTest>

#include <cmath>

using namespace lookbench;
using namespace lookbench::test;

namespace {
constexpr int kSize = 96;

glm::vec3 sunAt(double elevationDegrees, double azimuthDegrees)
{
    const double e = glm::radians(elevationDegrees), a = glm::radians(azimuthDegrees);
    return glm::vec3(float(std::cos(e) * std::cos(a)), float(std::sin(e)), float(std::cos(e) * std::sin(a)));
}

// A black environment whose maps carry a sun: only the sun lights the frame.
std::shared_ptr<EnvironmentMaps> sunOnly(const glm::vec3& direction, float radiusDegrees, const glm::vec3& irradiance)
{
    auto maps = makeConstantEnvironment(glm::vec3(0.0f));
    maps->sun.present = true;
    maps->sun.direction = glm::normalize(direction);
    maps->sun.angularRadius = glm::radians(radiusDegrees);
    maps->sun.irradiance = irradiance;
    return maps;
}

SceneDescription sphereOnGround(bool ground)
{
    SceneDescription s = bareScene();
    s.options.msaaSamples = 1;
    s.options.multiScatter = false;
    s.environment.background = BackgroundMode::SolidColor;
    s.environment.backgroundColor = glm::vec3(0.0f);
    s.material.baseColor = glm::vec3(0.6f, 0.5f, 0.4f);
    s.material.roughness = 0.6f;
    s.objects.sphereTransform.position = glm::vec3(0.0f, 0.8f, 0.0f);
    s.objects.sphereTransform.scale = glm::vec3(0.5f);
    s.objects.showPlane = ground;
    s.objects.planeTransform = Transform{};
    s.objects.planeTransform.scale = glm::vec3(8.0f, 1.0f, 8.0f);
    s.camera.target = glm::vec3(0.0f, 0.3f, 0.0f);
    s.camera.pitchDegrees = 50.0f;
    s.camera.distance = 4.5f;
    return s;
}

// Whether the ray from p toward L crosses the sphere (c, r), and its closest approach's margin.
double sphereMargin(const glm::dvec3& p, const glm::dvec3& L, const glm::dvec3& c, double r)
{
    const glm::dvec3 o = c - p;
    const double t = glm::dot(o, L);
    if (t <= 0.0)
        return 1e9;
    return glm::length(o - t * L) - r; // < 0: blocked
}
} // namespace

class SunLightTest : public QObject {
    Q_OBJECT
    std::unique_ptr<HeadlessContext> m_context;

private slots:
    void initTestCase() { m_context = requireContext(); }

    void keyBitsOnlyWithASplitSun()
    {
        HeadlessRenderer h(sunOnly(sunAt(40, 60), 0.5f, glm::vec3(3.0f)));
        SceneDescription s = sphereOnGround(false);
        h.renderHdr(s, 32, 32);
        QVERIFY(h.renderer.lastFrame().shaderKey.find("USE_SUN_LIGHT") != std::string::npos);
        QVERIFY(h.renderer.lastFrame().shaderKey.find("USE_SUN_SHADOWS") != std::string::npos);
        s.environment.sunShadows = false;
        h.renderHdr(s, 32, 32);
        QVERIFY(h.renderer.lastFrame().shaderKey.find("USE_SUN_LIGHT") != std::string::npos);
        QVERIFY(h.renderer.lastFrame().shaderKey.find("USE_SUN_SHADOWS") == std::string::npos);
        // The reference integrates the whole HDRI: no sun light of its own.
        h.renderer.renderHdrOnly(s, 32, 32, true);
        QVERIFY(h.renderer.lastFrame().shaderKey.find("USE_SUN") == std::string::npos);
        // Maps without a sun: nothing of it.
        HeadlessRenderer plain(makeConstantEnvironment(glm::vec3(1.0f)));
        plain.renderHdr(sphereOnGround(false), 32, 32);
        QVERIFY(plain.renderer.lastFrame().shaderKey.find("USE_SUN") == std::string::npos);
    }

    // The sphere lit by the sun alone against sunLightBrdfCosine at each pixel's analytic normal.
    void shadingMatchesTheCppTwin()
    {
        for (float rotation : {0.0f, 70.0f})
            for (float metallic : {0.0f, 1.0f}) {
                const glm::vec3 irradiance(2.0f, 1.5f, 1.0f);
                HeadlessRenderer h(sunOnly(sunAt(35, 50), 1.0f, irradiance));
                SceneDescription s = sphereOnGround(false);
                s.environment.rotationDegrees = rotation;
                s.environment.sunShadows = false;
                s.material.metallic = metallic;
                const HdrFrame frame = h.renderHdr(s, kSize, kSize);
                // The sun turns with the environment (+rotation about +Y).
                const double turn = glm::radians(double(rotation));
                const glm::dvec3 d(sunAt(35, 50));
                const glm::dvec3 L(d.x * std::cos(turn) + d.z * std::sin(turn), d.y, -d.x * std::sin(turn) + d.z * std::cos(turn));
                double sq = 0.0, worst = 0.0;
                int count = 0;
                for (const SurfacePixel& px : surfacePixels(s, kSize, kSize)) {
                    sun::SunSurface surface;
                    surface.N = px.N;
                    surface.V = px.V;
                    if (glm::dot(surface.N, L) < 0.15 || glm::dot(surface.N, surface.V) < 0.2)
                        continue; // the terminator and the silhouette: tessellation, not shading
                    surface.perceptualRoughness = s.material.roughness;
                    const glm::dvec3 base(s.material.baseColor);
                    surface.f0 = glm::mix(glm::dvec3(0.04), base, double(metallic));
                    surface.diffuseColor = base * (1.0 - metallic);
                    const glm::dvec3 expected = sun::sunLightBrdfCosine(surface, L, glm::radians(1.0)) * glm::dvec3(irradiance);
                    const glm::vec3 got = frame.at(px.x, px.y);
                    const double e = luminance(glm::vec3(expected)), g = luminance(got);
                    const double rel = (g - e) / std::max(e, 1e-3);
                    sq += rel * rel;
                    worst = std::max(worst, std::abs(rel));
                    ++count;
                }
                const double rms = std::sqrt(sq / std::max(count, 1));
                qInfo("rotation %.0f, metallic %.0f: GPU vs C++ twin over %d pixels: RMS %.4f, worst %.4f", double(rotation),
                      double(metallic), count, rms, worst);
                QVERIFY(count > 300);
                QVERIFY(rms < 0.01);   // the 64 x 64 tessellation's normals and half floats
                QVERIFY(worst < 0.05);
            }
    }

    // A coated and a sheen sphere lit by the sun alone against the C++ twin of the whole stack
    // (math/sun_layers.h): the layered lobes see the split sun, stacked over the base as every light.
    void layeredLobesMatchTheCppTwin()
    {
        int lutSize = 0;
        const std::vector<float>& sheenTable = SheenLut::table(&lutSize);
        for (const bool coat : {true, false}) {
            const glm::vec3 irradiance(2.0f, 1.5f, 1.0f);
            HeadlessRenderer h(sunOnly(sunAt(35, 50), 1.0f, irradiance));
            SceneDescription s = sphereOnGround(false);
            s.environment.sunShadows = false;
            brdf::LayeredSurface layered;
            if (coat) {
                s.material.clearcoat = 1.0f;
                s.material.clearcoatRoughness = 0.3f;
            } else {
                s.material.sheenColor = glm::vec3(0.9f, 0.8f, 1.0f);
                s.material.sheenRoughness = 0.4f;
            }
            layered.clearcoat = s.material.clearcoat;
            layered.clearcoatRoughness = s.material.clearcoatRoughness;
            layered.sheenColor = glm::dvec3(s.material.sheenColor);
            layered.sheenRoughness = s.material.sheenRoughness;
            layered.base.perceptualRoughness = s.material.roughness;
            layered.base.diffuseColor = glm::dvec3(s.material.baseColor);
            const HdrFrame frame = h.renderHdr(s, kSize, kSize);
            QVERIFY(h.renderer.lastFrame().shaderKey.find(coat ? "MATERIAL_CLEARCOAT" : "MATERIAL_SHEEN") !=
                    std::string::npos);
            const glm::dvec3 L(sunAt(35, 50));
            double sq = 0.0, sqDark = 0.0, peakGain = 0.0;
            int count = 0;
            for (const SurfacePixel& px : surfacePixels(s, kSize, kSize)) {
                const glm::dvec3 &N = px.N, &V = px.V;
                if (glm::dot(N, L) < 0.15 || glm::dot(N, V) < 0.2)
                    continue; // the terminator and the silhouette: tessellation, not shading
                const double NdotV = glm::dot(N, V);
                const double sheenAlbedo =
                    coat ? 0.0 : brdf::sampleSheenLut(sheenTable, lutSize, NdotV, layered.sheenRoughness);
                const glm::dvec2 lut = brdfLutAt(NdotV, layered.clearcoatRoughness);
                const double coatAlbedo = brdf::kClearcoatF0 * lut.x + lut.y;
                const double radius = glm::radians(1.0);
                const glm::dvec3 e = sun::sunLayeredBrdfCosine(layered, sheenAlbedo, coatAlbedo, N, N, V, L, radius) *
                                     glm::dvec3(irradiance);
                const glm::dvec3 dark =
                    sun::sunLayeredBrdfCosine(layered, sheenAlbedo, coatAlbedo, N, N, V, L, radius, false) *
                    glm::dvec3(irradiance);
                const double expected = luminance(glm::vec3(e)), got = luminance(frame.at(px.x, px.y));
                const double rel = (got - expected) / std::max(expected, 1e-3);
                const double lumDark = luminance(glm::vec3(dark));
                const double relDark = (got - lumDark) / std::max(lumDark, 1e-3);
                sq += rel * rel;
                sqDark += relDark * relDark;
                peakGain = std::max(peakGain, expected / std::max(lumDark, 1e-6));
                ++count;
            }
            const double rms = std::sqrt(sq / std::max(count, 1)), rmsDark = std::sqrt(sqDark / std::max(count, 1));
            qInfo("%s sphere under the sun alone: GPU vs C++ twin over %d pixels: RMS %.4f (vs the twin with dark "
                  "layers %.4f); the lit layers give up to %.2f times the light of dark ones",
                  coat ? "coated" : "sheen", count, rms, rmsDark, peakGain);
            QVERIFY(count > 300);
            QVERIFY(rms < 0.01);
            QVERIFY(rmsDark > 3.0 * rms && peakGain > 1.5); // the lobes' own share of the sun is there
        }
    }

    // Ground pixels in the sun's shadow (the ray to the sun's centre crosses the sphere by more than
    // the penumbra's half-width) keep under 5 % of their light, those clear of it at least 99 %.
    void shadowAgainstGeometry()
    {
        int penumbra[2] = {0, 0};
        for (int sizeIndex = 0; sizeIndex < 2; ++sizeIndex) {
            const float radius = sizeIndex == 0 ? 0.5f : 3.0f;
            const glm::vec3 direction = sunAt(50, 30);
            HeadlessRenderer h(sunOnly(direction, radius, glm::vec3(3.0f)));
            SceneDescription on = sphereOnGround(true), off = sphereOnGround(true);
            off.environment.sunShadows = false;
            const HdrFrame a = h.renderHdr(on, kSize, kSize), b = h.renderHdr(off, kSize, kSize);
            QVERIFY(a.allFinite());
            const auto pos = render::renderAov(on, render::RayScene(on, nullptr), render::AovKind::Position, kSize, kSize);
            const glm::dvec3 L = glm::normalize(glm::dvec3(direction)), c(0.0, 0.8, 0.0);
            int dark = 0, lit = 0, badDark = 0, badLit = 0;
            for (int i = 0; i < kSize * kSize; ++i) {
                const glm::dvec3 p(pos[size_t(i) * 4], pos[size_t(i) * 4 + 1], pos[size_t(i) * 4 + 2]);
                if (pos[size_t(i) * 4 + 3] == 0.0f || std::abs(p.y) > 1e-4)
                    continue;
                const double lb = luminance(b.at(i % kSize, i / kSize));
                if (lb <= 1e-4)
                    continue;
                const double ratio = luminance(a.at(i % kSize, i / kSize)) / lb;
                const double margin = sphereMargin(p, L, c, 0.5);
                // The penumbra's half-width: the distance to the sphere times tan(radius), plus 3 texels.
                const double band = glm::length(c - p) * std::tan(glm::radians(double(radius))) + 0.02;
                if (margin < -band) {
                    ++dark;
                    badDark += ratio > 0.05;
                } else if (margin > band) {
                    ++lit;
                    badLit += ratio < 0.99;
                } else {
                    penumbra[sizeIndex] += ratio > 0.1 && ratio < 0.9;
                }
            }
            qInfo("%.1f deg sun: %d shadowed ground pixels (%d too bright), %d lit (%d too dark), %d in the penumbra",
                  double(radius), dark, badDark, lit, badLit, penumbra[sizeIndex]);
            QVERIFY(dark > 100 && lit > 1000);
            QCOMPARE(badDark, 0);
            QCOMPARE(badLit, 0);
        }
        QVERIFY(penumbra[1] > 2 * penumbra[0]); // a larger sun, a wider soft edge
    }
};

QTEST_MAIN(SunLightTest)
#include "test_sun_light.moc"
