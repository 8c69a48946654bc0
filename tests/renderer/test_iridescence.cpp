// The iridescent lobe on the GPU (KHR_materials_iridescence, docs/lobe-iridescence.md): each sphere
// pixel under a point light and in a constant environment against the CPU twin
// (renderer/math/iridescent_lobe.h), zero thickness and a zero factor map giving the base exactly,
// the thickness map's G choosing minimum..maximum, finite output at the extremes, the white furnace
// for dielectric and metal over roughness and thickness, the permutation bit only when the factor
// makes it matter, and the RMS against the reference mode (film Fresnel per sample at VdotH), printed.
#include "material/material_lobes.h"
#include "math/constants.h"
#include "math/iridescence.h"
#include "math/iridescent_lobe.h"
#include "render/material_gpu.h"
#include "render/reference_renderer.h"
#include "scene/camera.h"
#include "support/brdf_lut_lookup.h"
#include "support/headless_renderer.h"
#include "support/test_environments.h"
#include "support/test_scenes.h"
#include "support/test_support.h"

#include <OpenImageIO/typedesc.h>
#include <QTest>

#include <algorithm>
#include <cmath>
#include <optional>

using namespace lookbench;
using namespace lookbench::test;

namespace {
constexpr int kSize = 48;

// The unit sphere's normal and view at a pixel centre (rows from the top), by ray casting.
std::optional<std::pair<glm::dvec3, glm::dvec3>> spherePoint(const SceneDescription& scene, int x, int y, int size,
                                                             glm::dvec3* position)
{
    const glm::mat4 viewProj = projectionMatrix(scene.camera, 1.0f) * viewMatrix(scene.camera);
    const glm::dmat4 inv = glm::inverse(glm::dmat4(viewProj));
    const double ndcX = (x + 0.5) / size * 2.0 - 1.0, ndcY = 1.0 - (y + 0.5) / size * 2.0;
    const glm::dvec4 a = inv * glm::dvec4(ndcX, ndcY, -1.0, 1.0), b = inv * glm::dvec4(ndcX, ndcY, 1.0, 1.0);
    const glm::dvec3 o = glm::dvec3(a) / a.w, d = glm::normalize(glm::dvec3(b) / b.w - o);
    const double h = glm::dot(o, d), c = glm::dot(o, o) - 1.0, disc = h * h - c;
    if (disc <= 0.0)
        return std::nullopt;
    *position = o + d * (-h - std::sqrt(disc));
    return std::make_pair(glm::normalize(*position), -d);
}

Material filmMaterial(glm::vec3 base, float metallic, float roughness, float factor, glm::vec2 thickness)
{
    Material m;
    m.baseColor = base;
    m.metallic = metallic;
    m.roughness = roughness;
    m.iridescence = factor;
    m.iridescenceIor = 1.3f;
    m.iridescenceThickness = thickness;
    return m;
}

// The CPU twin's surface for a material without maps (dielectric F0 from IOR 1.5).
brdf::IridescentSurface cpuSurface(const Material& m)
{
    brdf::IridescentSurface s;
    const glm::dvec3 base(m.baseColor);
    s.f0 = glm::mix(glm::dvec3(0.04), base, double(m.metallic));
    s.diffuseColor = base * (1.0 - double(m.metallic));
    s.perceptualRoughness = std::max(double(m.roughness), double(kMinShadingRoughness));
    s.factor = m.iridescence;
    s.filmIor = m.iridescenceIor;
    s.thicknessNm = m.iridescenceThickness.y;
    return s;
}

struct Extremes {
    float min = 1e9f, max = -1e9f;
};

Extremes sphereExtremes(const HdrFrame& f)
{
    Extremes e;
    const float r = 0.25f * float(std::min(f.width, f.height));
    for (int y = 0; y < f.height; ++y)
        for (int x = 0; x < f.width; ++x) {
            const float dx = float(x) + 0.5f - 0.5f * float(f.width), dy = float(y) + 0.5f - 0.5f * float(f.height);
            if (dx * dx + dy * dy > r * r)
                continue;
            for (int c = 0; c < 3; ++c) {
                e.min = std::min(e.min, f.at(x, y)[c]);
                e.max = std::max(e.max, f.at(x, y)[c]);
            }
        }
    return e;
}

double maxDifference(const HdrFrame& a, const HdrFrame& b)
{
    double worst = 0.0;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x)
            for (int c = 0; c < 3; ++c)
                worst = std::max(worst, std::abs(double(a.at(x, y)[c]) - double(b.at(x, y)[c])));
    return worst;
}

std::string keyOf(const Material& m)
{
    return render::materialKey(ShaderKey{}, m, render::MaterialTextures{}).toString();
}

struct Comparison {
    double worst = 0.0, mean = 0.0, worstNdotV = 1.0;
    int pixels = 0;
};
} // namespace

class IridescenceTest : public QObject {
    Q_OBJECT
    std::unique_ptr<HeadlessContext> m_context;

private slots:
    void initTestCase() { m_context = requireContext(); }

    // Off costs nothing: factor 0 keeps the plain key whatever the IOR, thickness or maps; on sets bit 29.
    void keyOnlyWhenFactorMatters()
    {
        Material m;
        const std::string plain = keyOf(m);
        m.iridescenceIor = 2.0f;
        m.iridescenceThickness = glm::vec2(50.0f, 900.0f);
        render::MaterialTextures maps;
        maps.ids[size_t(TextureSlot::Iridescence)] = 1;
        maps.ids[size_t(TextureSlot::IridescenceThickness)] = 2;
        QCOMPARE(keyOf(m), plain);
        QCOMPARE(render::materialKey(ShaderKey{}, m, maps).toString(), plain);
        QVERIFY(!iridescenceOn(m));
        m.iridescence = 0.01f;
        QCOMPARE(keyOf(m), std::string("MATERIAL_IRIDESCENCE"));
        QCOMPARE(render::materialKey(ShaderKey{}, m, {}).bits() & (1u << 29), 1u << 29);
    }

    // Per sphere pixel with NdotV > 0.2, the GPU equals the CPU twin under a point light: GGX, the
    // direct Smith, F = mix(Schlick(VdotH), F_film(NdotV), factor) on the specular and the (1 - F)
    // diffuse, the compensation from the LUT. Tolerance as the anisotropic lobe's (analytic against
    // tessellated normals): worst 4e-2 relative, mean 3e-3.
    void punctualMatchesCpu_data()
    {
        QTest::addColumn<float>("metallic");
        QTest::addColumn<float>("factor");
        QTest::addColumn<float>("thickness");
        QTest::newRow("dielectric 400 nm") << 0.0f << 1.0f << 400.0f;
        QTest::newRow("dielectric 250 nm half") << 0.0f << 0.5f << 250.0f;
        QTest::newRow("metal 300 nm") << 1.0f << 1.0f << 300.0f;
        QTest::newRow("half metal 700 nm") << 0.5f << 0.8f << 700.0f;
    }
    void punctualMatchesCpu()
    {
        QFETCH(float, metallic);
        QFETCH(float, factor);
        QFETCH(float, thickness);
        HeadlessRenderer gpu; // no environment: the light alone
        SceneDescription s = bareScene();
        s.options.msaaSamples = 1;
        s.options.multiScatter = true;
        s.light.enabled = true;
        s.light.position = glm::vec3(2.0f, 1.5f, 2.5f);
        s.light.color = glm::vec3(1.0f);
        s.light.intensity = 8.0f;
        s.material = filmMaterial(glm::vec3(0.9f, 0.6f, 0.3f), metallic, 0.4f, factor, glm::vec2(100.0f, thickness));
        const HdrFrame f = gpu.renderHdr(s, kSize, kSize);
        QVERIFY(gpu.renderer.lastFrame().shaderKey.find("MATERIAL_IRIDESCENCE") != std::string::npos);
        brdf::IridescentSurface surface = cpuSurface(s.material);
        Comparison c;
        for (int y = 0; y < kSize; ++y)
            for (int x = 0; x < kSize; ++x) {
                glm::dvec3 p;
                const auto nv = spherePoint(s, x, y, kSize, &p);
                if (!nv || glm::dot(nv->first, nv->second) <= 0.2)
                    continue;
                const glm::dvec3 N = nv->first, V = nv->second;
                const double NdotV = std::clamp(glm::dot(N, V), 1e-4, 1.0);
                const glm::dvec2 lut = brdfLutAt(NdotV, surface.perceptualRoughness);
                surface.specularCompensation = 1.0 + surface.f0 * (1.0 / (lut.x + lut.y) - 1.0);
                const glm::dvec3 toLight = glm::dvec3(s.light.position) - p;
                const double d2 = glm::dot(toLight, toLight);
                const glm::dvec3 want = brdf::iridescentPunctualBrdfCosine(surface, N, V, toLight / std::sqrt(d2)) *
                                        (double(s.light.intensity) / d2);
                const glm::vec3 got = f.at(x, y);
                for (int k = 0; k < 3; ++k) {
                    const double rel = (double(got[k]) - want[k]) / std::max(want[k], 0.05);
                    c.worst = std::max(c.worst, std::abs(rel));
                    c.mean += rel;
                }
                ++c.pixels;
            }
        QVERIFY(c.pixels > 200);
        c.mean /= 3.0 * c.pixels;
        qInfo("iridescence metallic %.1f factor %.1f %.0f nm under a point light: worst relative |GPU - CPU| %.2e, "
              "mean %+.2e over %d px",
              double(metallic), double(factor), double(thickness), c.worst, c.mean, c.pixels);
        QVERIFY2(c.worst < 4e-2, qPrintable(QString::number(c.worst)));
        QVERIFY2(std::abs(c.mean) < 3e-3, qPrintable(QString::number(c.mean)));
    }

    // In a constant environment of radiance 1 (prefiltered radiance and irradiance both 1), each pixel
    // is the split-sum weights' albedo: specular + multiple scattering + diffuse x what the film and
    // base leave. GPU against iridescentSplitSumWeights over the sphere, NdotV > 0.1. Tolerance 3.5e-2
    // absolute worst, mean 2e-3: at the rim the film's Fresnel (not limited by the roughness, as the base's
    // Schlick is) climbs fastest with NdotV, so the tessellated normal's NdotV error shows most there
    // (2.65e-2 at NdotV 0.124 on the r = 0.7 metal; the same metal without the film 5.0e-3).
    void environmentMatchesCpu_data()
    {
        QTest::addColumn<float>("metallic");
        QTest::addColumn<float>("roughness");
        QTest::addColumn<float>("factor");
        QTest::newRow("dielectric r=0.2") << 0.0f << 0.2f << 1.0f;
        QTest::newRow("dielectric r=0.7") << 0.0f << 0.7f << 1.0f;
        QTest::newRow("metal r=0.2") << 1.0f << 0.2f << 1.0f;
        QTest::newRow("metal r=0.7") << 1.0f << 0.7f << 1.0f;
        QTest::newRow("metal r=0.7 no film") << 1.0f << 0.7f << 0.0f;
    }
    void environmentMatchesCpu()
    {
        QFETCH(float, metallic);
        QFETCH(float, roughness);
        QFETCH(float, factor);
        HeadlessRenderer gpu(makeConstantEnvironment(glm::vec3(1.0f)));
        SceneDescription s = bareScene();
        s.options.msaaSamples = 1;
        s.options.multiScatter = true;
        s.material = filmMaterial(glm::vec3(0.2f, 0.3f, 0.5f), metallic, roughness, factor, glm::vec2(100.0f, 350.0f));
        const HdrFrame f = gpu.renderHdr(s, kSize, kSize);
        const brdf::IridescentSurface surface = cpuSurface(s.material);
        Comparison c;
        for (int y = 0; y < kSize; ++y)
            for (int x = 0; x < kSize; ++x) {
                glm::dvec3 p;
                const auto nv = spherePoint(s, x, y, kSize, &p);
                if (!nv || glm::dot(nv->first, nv->second) <= 0.1)
                    continue;
                const double NdotV = std::clamp(glm::dot(nv->first, nv->second), 1e-4, 1.0);
                const brdf::SplitSumWeights w = brdf::iridescentSplitSumWeights(
                    surface, NdotV, brdfLutAt(NdotV, surface.perceptualRoughness), true);
                const glm::dvec3 want = w.specular + w.multiScatter + w.dielectric * surface.diffuseColor;
                for (int k = 0; k < 3; ++k) {
                    const double d = double(f.at(x, y)[k]) - want[k];
                    if (std::abs(d) > c.worst)
                        c.worstNdotV = NdotV;
                    c.worst = std::max(c.worst, std::abs(d));
                    c.mean += d;
                }
                ++c.pixels;
            }
        QVERIFY(c.pixels > 200);
        c.mean /= 3.0 * c.pixels;
        qInfo("iridescence %.0f metallic %.0f r %.1f in a constant environment: worst |GPU - CPU| %.2e (at NdotV %.3f), "
              "mean %+.2e over %d px",
              double(factor), double(metallic), double(roughness), c.worst, c.worstNdotV, c.mean, c.pixels);
        QVERIFY2(c.worst < 3.5e-2, qPrintable(QString::number(c.worst)));
        QVERIFY2(std::abs(c.mean) < 2e-3, qPrintable(QString::number(c.mean)));
    }

    // No film gives the base exactly: thickness 0 (the lobe's weight is 0 there), or an Iridescence map
    // whose R is 0, or a thickness map whose G = 0 picks a minimum of 0; the same map with G = 1 picks
    // the maximum (as no map does). With a light and an environment, pixel for pixel (1e-4: the two
    // programs' rounding).
    void noFilmIsTheBase()
    {
        TempDir dir;
        const auto writeTexel = [&](const std::string& name, glm::vec3 v) {
            std::vector<float> px;
            for (int i = 0; i < 4 * 4; ++i)
                px.insert(px.end(), {v.x, v.y, v.z});
            QVERIFY(writeImageFile(dir.file(name), 4, 4, 3, OIIO::TypeDesc::UINT8, px));
        };
        writeTexel("black.png", glm::vec3(0.0f));
        writeTexel("white.png", glm::vec3(1.0f));
        HeadlessRenderer gpu(makeFaceEnvironment(sixColours()));
        SceneDescription s = bareScene();
        s.options.msaaSamples = 1;
        s.light.enabled = true;
        s.light.position = glm::vec3(2.0f, 1.5f, 2.5f);
        s.light.intensity = 8.0f;
        s.material = filmMaterial(glm::vec3(0.6f, 0.3f, 0.2f), 0.3f, 0.35f, 0.0f, glm::vec2(0.0f, 400.0f));
        const HdrFrame base = gpu.renderHdr(s, kSize, kSize);
        s.material.iridescence = 1.0f;
        const HdrFrame film = gpu.renderHdr(s, kSize, kSize);
        s.material.iridescenceThickness = glm::vec2(0.0f);
        const HdrFrame zeroThickness = gpu.renderHdr(s, kSize, kSize);
        QVERIFY(gpu.renderer.lastFrame().shaderKey.find("MATERIAL_IRIDESCENCE") != std::string::npos);
        s.material.iridescenceThickness = glm::vec2(0.0f, 400.0f);
        s.material.texture(TextureSlot::Iridescence) = TextureRef{dir.file("black.png"), TextureColorSpace::Raw, {}};
        const HdrFrame zeroMap = gpu.renderHdr(s, kSize, kSize);
        s.material.texture(TextureSlot::Iridescence) = TextureRef{};
        s.material.texture(TextureSlot::IridescenceThickness) = TextureRef{dir.file("black.png"), TextureColorSpace::Raw, {}};
        const HdrFrame minimum = gpu.renderHdr(s, kSize, kSize);
        s.material.texture(TextureSlot::IridescenceThickness) = TextureRef{dir.file("white.png"), TextureColorSpace::Raw, {}};
        const HdrFrame maximum = gpu.renderHdr(s, kSize, kSize);
        qInfo("|film - base| %.4f; against the base: thickness 0 %.2e, R = 0 map %.2e, G = 0 map %.2e; "
              "G = 1 map against no map %.2e",
              maxDifference(film, base), maxDifference(zeroThickness, base), maxDifference(zeroMap, base),
              maxDifference(minimum, base), maxDifference(maximum, film));
        QVERIFY(maxDifference(film, base) > 0.02);
        QVERIFY(maxDifference(zeroThickness, base) < 1e-4);
        QVERIFY(maxDifference(zeroMap, base) < 1e-4);
        QVERIFY(maxDifference(minimum, base) < 1e-4);
        QVERIFY(maxDifference(maximum, film) < 1e-4);
    }

    // Finite everywhere at the extremes: roughness 0 and 1, the silhouette's NdotV near 0, films of 0,
    // 1 and 1e5 nm, film IOR 1 and 4, a white metal (F0 = 1), with a light and an environment, in real
    // time and in the reference.
    void extremesAreFinite()
    {
        HeadlessRenderer gpu(makeConstantEnvironment(glm::vec3(0.5f)));
        SceneDescription s = bareScene();
        s.light.enabled = true;
        s.light.position = glm::vec3(0.0f, 0.3f, 3.0f);
        s.light.intensity = 8.0f;
        for (float roughness : {0.0f, 1.0f})
            for (float metallic : {0.0f, 1.0f})
                for (float ior : {1.0f, 4.0f})
                    for (float thickness : {0.0f, 1.0f, 1e5f}) {
                        s.material = filmMaterial(glm::vec3(1.0f), metallic, roughness, 1.0f, glm::vec2(0.0f, thickness));
                        s.material.iridescenceIor = ior;
                        const HdrFrame f = gpu.renderHdr(s, kSize, kSize);
                        QVERIFY2(f.allFinite(), qPrintable(QString("r %1 metal %2 ior %3 d %4")
                                                               .arg(roughness).arg(metallic).arg(ior).arg(thickness)));
                        QVERIFY(luminance(f.centre()) > 0.0f);
                    }
        ReferenceRenderer reference(gpu.shaders, gpu.renderer);
        ReferenceSettings settings = reference.settings();
        settings.maxSamplesPerPixel = 16;
        reference.setSettings(settings);
        s.material = filmMaterial(glm::vec3(1.0f), 1.0f, 0.0f, 1.0f, glm::vec2(0.0f, 1e5f));
        while (reference.wantsMoreFrames(s, kSize, kSize))
            reference.render(s, RenderTarget{0, kSize, kSize});
        QVERIFY(std::isfinite(reference.stats().rmsDifference));
    }

    // White furnace (white base, constant environment of radiance 1, no light): every sphere pixel in
    // [0.8, 1 + 5e-3] (test_lobes_furnace's tolerance) for dielectric and metal, roughness 0..1, films
    // of 100 to 1200 nm.
    void whiteFurnace_data()
    {
        QTest::addColumn<float>("metallic");
        QTest::addColumn<float>("roughness");
        QTest::addColumn<float>("thickness");
        for (float metallic : {0.0f, 1.0f})
            for (float roughness : {0.0f, 0.5f, 1.0f})
                for (float thickness : {100.0f, 250.0f, 400.0f, 1200.0f})
                    QTest::addRow("%s r=%.2f %.0f nm", metallic > 0 ? "metal" : "dielectric", double(roughness),
                                  double(thickness))
                        << metallic << roughness << thickness;
    }
    void whiteFurnace()
    {
        QFETCH(float, metallic);
        QFETCH(float, roughness);
        QFETCH(float, thickness);
        HeadlessRenderer gpu(makeConstantEnvironment(glm::vec3(1.0f)));
        SceneDescription scene = bareScene();
        scene.material = filmMaterial(glm::vec3(1.0f), metallic, roughness, 1.0f, glm::vec2(100.0f, thickness));
        scene.options.multiScatter = true;
        const Extremes e = sphereExtremes(gpu.renderHdr(scene, 64, 64));
        qInfo("iridescence furnace metallic %.0f r %.2f %.0f nm: min %.5f max %.5f", double(metallic), double(roughness),
              double(thickness), double(e.min), double(e.max));
        QVERIFY(gpu.renderer.lastFrame().shaderKey.find("MATERIAL_IRIDESCENCE") != std::string::npos);
        QVERIFY2(e.min >= 0.8f && e.max <= 1.0f + 5e-3f, qPrintable(QString("min %1 max %2").arg(e.min).arg(e.max)));
    }

    // The real-time frame against the reference mode (the film's Fresnel per sample at VdotH, the
    // real-time path's once at NdotV): RMS printed and bounded at ~1.3 times the measured value
    // (docs/lobe-iridescence.md), the same base without the film as the yardstick.
    void referenceRms_data()
    {
        QTest::addColumn<float>("metallic");
        QTest::addColumn<float>("factor");
        QTest::addColumn<bool>("studio");
        QTest::addColumn<double>("bound");
        QTest::newRow("dielectric no film constant") << 0.0f << 0.0f << false << 0.03;
        QTest::newRow("dielectric film constant") << 0.0f << 1.0f << false << 0.04;
        QTest::newRow("metal no film constant") << 1.0f << 0.0f << false << 0.015;
        QTest::newRow("metal film constant") << 1.0f << 1.0f << false << 0.05;
        QTest::newRow("dielectric no film studio") << 0.0f << 0.0f << true << 0.27;
        QTest::newRow("dielectric film studio") << 0.0f << 1.0f << true << 0.25;
        QTest::newRow("metal no film studio") << 1.0f << 0.0f << true << 0.9;
        QTest::newRow("metal film studio") << 1.0f << 1.0f << true << 0.85;
    }
    void referenceRms()
    {
        QFETCH(float, metallic);
        QFETCH(float, factor);
        QFETCH(bool, studio);
        QFETCH(double, bound);
        HeadlessRenderer gpu(studio ? nullptr : makeConstantEnvironment(glm::vec3(1.0f)));
        if (studio)
            gpu.renderer.setEnvironment(bakeShippedHdriSmall(gpu.shaders, "studio.exr"));
        SceneDescription s = bareScene();
        s.options.msaaSamples = 1;
        s.options.multiScatter = true;
        s.material = filmMaterial(glm::vec3(0.9f, 0.7f, 0.5f), metallic, 0.3f, factor, glm::vec2(100.0f, 400.0f));
        if (metallic == 0.0f)
            s.material.baseColor = glm::vec3(0.05f, 0.05f, 0.08f); // a dark base shows the film
        ReferenceRenderer reference(gpu.shaders, gpu.renderer);
        ReferenceSettings settings = reference.settings();
        settings.maxSamplesPerPixel = 256;
        reference.setSettings(settings);
        while (reference.wantsMoreFrames(s, kSize, kSize))
            reference.render(s, RenderTarget{0, kSize, kSize});
        const ReferenceStats st = reference.stats();
        qInfo("iridescence factor %.1f metallic %.0f, %s: RMS %.5f, relative RMS %.4f over %.0f px (%d spp)",
              double(factor), double(metallic), studio ? "studio" : "constant", st.rmsDifference,
              st.rmsRelativeDifference, st.objectPixels, st.samplesPerPixel);
        QVERIFY(st.objectPixels > 0.1 * kSize * kSize);
        QVERIFY(std::isfinite(st.rmsDifference));
        const double measured = studio ? st.rmsDifference : st.rmsRelativeDifference;
        QVERIFY2(measured < bound, qPrintable(QString::number(measured)));
    }
};

QTEST_GUILESS_MAIN(IridescenceTest)
#include "test_iridescence.moc"
