// The anisotropic lobe on the GPU (KHR_materials_anisotropy, docs/lobe-anisotropy.md): each sphere
// pixel under a point light against the CPU twin (renderer/math/anisotropic_brdf.h), the white
// furnace for strength and roughness 0..1 on dielectric and metal, finite output at the sphere's
// poles and with degenerate tangents, the highlight visibly stretched along the anisotropy direction
// (and turned by the rotation), the permutation bit only when the strength makes it matter, and the
// RMS against the reference mode (the bent-normal IBL approximation's error), printed and bounded.
#include "material/material_lobes.h"
#include "math/anisotropic_brdf.h"
#include "math/brdf.h"
#include "math/constants.h"
#include "render/material_gpu.h"
#include "render/reference_renderer.h"
#include "scene/camera.h"
#include "support/brdf_lut_lookup.h"
#include "support/headless_renderer.h"
#include "support/test_environments.h"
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

SceneDescription litScene(float strength, float rotation)
{
    SceneDescription s = bareScene();
    s.options.msaaSamples = 1;
    s.options.multiScatter = true;
    s.light.enabled = true;
    s.light.position = glm::vec3(2.0f, 1.5f, 2.5f);
    s.light.color = glm::vec3(1.0f);
    s.light.intensity = 8.0f;
    s.material.baseColor = glm::vec3(0.9f, 0.6f, 0.3f);
    s.material.metallic = 0.5f;
    s.material.roughness = 0.4f;
    s.material.anisotropy = strength;
    s.material.anisotropyRotation = rotation;
    return s;
}

struct Extent {
    int along = 0, across = 0; // pixels above half the peak, on the row and the column through the peak
};

// The highlight's extent on screen: the brightest pixel's row (horizontal: the sphere's tangent at
// its front) and column (vertical: the bitangent), counted contiguously above half its luminance.
Extent highlightExtent(const HdrFrame& f)
{
    int px = 0, py = 0;
    float peak = -1.0f;
    for (int y = 0; y < f.height; ++y)
        for (int x = 0; x < f.width; ++x)
            if (luminance(f.at(x, y)) > peak) {
                peak = luminance(f.at(x, y));
                px = x;
                py = y;
            }
    const auto run = [&](int dx, int dy) {
        int n = 0;
        for (int x = px + dx, y = py + dy; x >= 0 && y >= 0 && x < f.width && y < f.height; x += dx, y += dy, ++n)
            if (luminance(f.at(x, y)) < 0.5f * peak)
                break;
        return n;
    };
    return {1 + run(1, 0) + run(-1, 0), 1 + run(0, 1) + run(0, -1)};
}

float sphereMin(const HdrFrame& f, float* max)
{
    float lo = 1e9f;
    *max = -1e9f;
    const float r = 0.25f * float(std::min(f.width, f.height));
    for (int y = 0; y < f.height; ++y)
        for (int x = 0; x < f.width; ++x) {
            const float dx = float(x) + 0.5f - 0.5f * float(f.width), dy = float(y) + 0.5f - 0.5f * float(f.height);
            if (dx * dx + dy * dy > r * r)
                continue;
            for (int c = 0; c < 3; ++c) {
                lo = std::min(lo, f.at(x, y)[c]);
                *max = std::max(*max, f.at(x, y)[c]);
            }
        }
    return lo;
}

std::string keyOf(const Material& m)
{
    return render::materialKey(ShaderKey{}, m, render::MaterialTextures{}).toString();
}
} // namespace

class AnisotropyTest : public QObject {
    Q_OBJECT
    std::unique_ptr<HeadlessContext> m_context;

private slots:
    void initTestCase() { m_context = requireContext(); }

    // Off costs nothing: strength 0 keeps the key whatever the rotation or the map; on sets the bit.
    void keyOnlyWhenStrengthMatters()
    {
        Material m;
        const std::string plain = keyOf(m);
        m.anisotropyRotation = 1.2f;
        render::MaterialTextures mapOnly;
        mapOnly.ids[size_t(TextureSlot::Anisotropy)] = 1;
        QCOMPARE(keyOf(m), plain);
        QCOMPARE(render::materialKey(ShaderKey{}, m, mapOnly).toString(), plain);
        QVERIFY(!anisotropyOn(m));
        m.anisotropy = 0.01f;
        QCOMPARE(keyOf(m), std::string("MATERIAL_ANISOTROPY"));
        // The lobe needs the tangent frame: vertex tangents are kept for it.
        ShaderKey withTangents;
        withTangents.set(ShaderFeature::HasVertexTangents);
        QVERIFY(render::materialKey(withTangents, m, {}).has(ShaderFeature::HasVertexTangents));
        QVERIFY(render::materialKey(withTangents, m, {}).normalised().has(ShaderFeature::HasVertexTangents));
    }

    // Per sphere pixel with NdotV > 0.2, the GPU equals the CPU twin: the anisotropic D and V, Fresnel,
    // the (1 - F) diffuse and the compensation from the LUT at anisotropicLutRoughness, in the frame of
    // the sphere's analytic tangent (+phi, horizontal) rotated by anisotropyRotation. Tolerances:
    // worst 4e-2 relative (analytic against tessellated normals and tangents; the stretched highlight's
    // gradient is steeper than an isotropic one's: 2.95e-2 measured at strength 0.8, where
    // test_lobes_punctual allows 3e-2), mean 3e-3 (a wrong term biases it by percents).
    void punctualMatchesCpu_data()
    {
        QTest::addColumn<float>("strength");
        QTest::addColumn<float>("rotation");
        QTest::newRow("strength 0.8") << 0.8f << 0.0f;
        QTest::newRow("strength 1, rotated 0.6") << 1.0f << 0.6f;
        QTest::newRow("strength 0.3, rotated -2") << 0.3f << -2.0f;
    }
    void punctualMatchesCpu()
    {
        QFETCH(float, strength);
        QFETCH(float, rotation);
        HeadlessRenderer gpu; // no environment: the light alone
        const SceneDescription s = litScene(strength, rotation);
        const HdrFrame f = gpu.renderHdr(s, kSize, kSize);
        QVERIFY(gpu.renderer.lastFrame().shaderKey.find("MATERIAL_ANISOTROPY") != std::string::npos);
        const double r = 0.4, metallic = 0.5;
        const glm::dvec3 base(0.9, 0.6, 0.3);
        double worst = 0.0, mean = 0.0;
        int pixels = 0;
        for (int y = 0; y < kSize; ++y)
            for (int x = 0; x < kSize; ++x) {
                glm::dvec3 p;
                const auto nv = spherePoint(s, x, y, kSize, &p);
                if (!nv || glm::dot(nv->first, nv->second) <= 0.2)
                    continue;
                const glm::dvec3 N = nv->first, V = nv->second;
                const glm::dvec3 T = glm::normalize(glm::cross(glm::dvec3(0, 1, 0), N));
                brdf::AnisotropicSurface surface;
                surface.strength = strength;
                surface.frame = brdf::anisotropicFrame(N, T, glm::cross(N, T), rotation);
                surface.base.perceptualRoughness = r;
                surface.base.f0 = glm::mix(glm::dvec3(0.04), base, metallic);
                surface.base.diffuseColor = base * (1.0 - metallic);
                const double NdotV = std::clamp(glm::dot(N, V), 1e-4, 1.0);
                const glm::dvec2 lut = brdfLutAt(NdotV, brdf::anisotropicLutRoughness(r * r, strength));
                surface.base.specularCompensation = 1.0 + surface.base.f0 * (1.0 / (lut.x + lut.y) - 1.0);
                const glm::dvec3 toLight = glm::dvec3(s.light.position) - p;
                const double d2 = glm::dot(toLight, toLight);
                const glm::dvec3 want = brdf::anisotropicPunctualBrdfCosine(surface, V, toLight / std::sqrt(d2)) *
                                        (double(s.light.intensity) / d2);
                const glm::vec3 got = f.at(x, y);
                for (int c = 0; c < 3; ++c) {
                    const double rel = (double(got[c]) - want[c]) / std::max(want[c], 0.05);
                    worst = std::max(worst, std::abs(rel));
                    mean += rel;
                }
                ++pixels;
            }
        QVERIFY(pixels > 200);
        mean /= 3.0 * pixels;
        qInfo("anisotropy %.1f rotation %.1f under a point light: worst relative |GPU - CPU| %.2e, mean %+.2e over %d px",
              double(strength), double(rotation), worst, mean, pixels);
        QVERIFY2(worst < 4e-2, qPrintable(QString::number(worst)));
        QVERIFY2(std::abs(mean) < 3e-3, qPrintable(QString::number(mean)));
    }

    // White furnace (white base, constant environment of radiance 1, no light): every sphere pixel in
    // [0.8, 1 + 5e-3] (test_lobes_furnace's tolerance: the RGBA16F target's rounding and the LUT).
    void whiteFurnace_data()
    {
        QTest::addColumn<float>("metallic");
        QTest::addColumn<float>("roughness");
        QTest::addColumn<float>("strength");
        for (float metallic : {0.0f, 1.0f})
            for (float roughness : {0.0f, 0.5f, 1.0f})
                for (float strength : {0.25f, 0.5f, 1.0f})
                    QTest::addRow("%s r=%.2f s=%.2f", metallic > 0 ? "metal" : "dielectric", double(roughness),
                                  double(strength))
                        << metallic << roughness << strength;
    }
    void whiteFurnace()
    {
        QFETCH(float, metallic);
        QFETCH(float, roughness);
        QFETCH(float, strength);
        HeadlessRenderer gpu(makeConstantEnvironment(glm::vec3(1.0f)));
        SceneDescription scene = bareScene();
        scene.material.baseColor = glm::vec3(1.0f);
        scene.material.metallic = metallic;
        scene.material.roughness = roughness;
        scene.material.anisotropy = strength;
        scene.material.anisotropyRotation = 0.7f;
        scene.options.multiScatter = true;
        const HdrFrame f = gpu.renderHdr(scene, 64, 64);
        float hi = 0.0f;
        const float lo = sphereMin(f, &hi);
        qInfo("anisotropy furnace metallic %.0f r %.2f s %.2f: min %.5f max %.5f", double(metallic), double(roughness),
              double(strength), double(lo), double(hi));
        QVERIFY(gpu.renderer.lastFrame().shaderKey.find("MATERIAL_ANISOTROPY") != std::string::npos);
        QVERIFY2(lo >= 0.8f && hi <= 1.0f + 5e-3f, qPrintable(QString("min %1 max %2").arg(lo).arg(hi)));
    }

    // The sphere seen down its pole (where every tangent of the UV sphere meets) and a quad whose
    // tangents are zero or along the normal: finite everywhere, in real time and in the reference.
    void polesAndDegenerateTangentsAreFinite()
    {
        HeadlessRenderer gpu(makeConstantEnvironment(glm::vec3(0.5f)));
        SceneDescription pole = litScene(1.0f, 0.3f);
        pole.material.roughness = 0.0f;
        pole.objects.sphereTransform.rotationDegrees = glm::vec3(90.0f, 0.0f, 0.0f);
        pole.light.position = glm::vec3(0.0f, 0.3f, 3.0f);
        const HdrFrame poleFrame = gpu.renderHdr(pole, kSize, kSize);
        QVERIFY(poleFrame.allFinite());
        QVERIFY(luminance(poleFrame.centre()) > 0.0f);
        for (const glm::vec4 tangent : {glm::vec4(0.0f), glm::vec4(0.0f, 0.0f, 1.0f, 1.0f)}) {
            auto model = quadModel(AlphaMode::Opaque, 1.0f, false);
            for (Vertex& v : model->primitives[0].mesh.vertices)
                v.tangent = tangent;
            model->primitives[0].mesh.hasTangents = true;
            // The quad's local normal is +Y (a ground plane rotated to face +Z): a tangent along it.
            if (tangent.z > 0.0f)
                for (Vertex& v : model->primitives[0].mesh.vertices)
                    v.tangent = glm::vec4(v.normal, 1.0f);
            gpu.renderer.setModel(model);
            SceneDescription quad = pole;
            quad.objects.showSphere = false;
            quad.objects.showModel = true;
            quad.objects.applyMaterialToModel = true;
            const HdrFrame q = gpu.renderHdr(quad, kSize, kSize);
            QVERIFY2(q.allFinite(), "degenerate tangents give a finite image");
            QVERIFY(luminance(q.centre()) > 0.0f);
        }
        gpu.renderer.setModel(nullptr);
        ReferenceRenderer reference(gpu.shaders, gpu.renderer);
        ReferenceSettings settings = reference.settings();
        settings.maxSamplesPerPixel = 16;
        reference.setSettings(settings);
        while (reference.wantsMoreFrames(pole, kSize, kSize))
            reference.render(pole, RenderTarget{0, kSize, kSize});
        QVERIFY(std::isfinite(reference.stats().rmsDifference));
    }

    // The lobe is visibly on: a metal of roughness 0.15 under a light beside the camera. Isotropic,
    // the highlight is round (extents along and across equal within a pixel); at strength 0.8 it is
    // stretched along the tangent (horizontal at the sphere's front) at least twice as long as it is
    // wide; rotated by pi / 2 the stretch turns vertical.
    void highlightIsStretched()
    {
        HeadlessRenderer gpu;
        SceneDescription s = litScene(0.0f, 0.0f);
        s.material.metallic = 1.0f;
        s.material.roughness = 0.15f;
        s.light.position = glm::vec3(0.4f, 0.3f, 4.0f);
        const Extent round = highlightExtent(gpu.renderHdr(s, 96, 96));
        s.material.anisotropy = 0.8f;
        const Extent stretched = highlightExtent(gpu.renderHdr(s, 96, 96));
        s.material.anisotropyRotation = float(kPi / 2.0);
        const Extent turned = highlightExtent(gpu.renderHdr(s, 96, 96));
        qInfo("highlight extent (along x across, px): isotropic %d x %d, strength 0.8 %d x %d, rotated %d x %d",
              round.along, round.across, stretched.along, stretched.across, turned.along, turned.across);
        QVERIFY(std::abs(round.along - round.across) <= 1);
        QVERIFY2(stretched.along >= 2 * stretched.across, "stretched along the tangent");
        QVERIFY2(turned.across >= 2 * turned.along, "the rotation turns the stretch");
    }

    // Turning anisotropy on at a vanishing strength changes nothing: the anisotropic program's
    // image-based specular faces the same dominant direction as the isotropic one (its bent normal is
    // N then), so the look does not jump when the slider leaves 0, rough metal under the studio HDRI.
    void aVanishingStrengthMatchesTheIsotropicImage()
    {
        HeadlessRenderer gpu;
        gpu.renderer.setEnvironment(bakeShippedHdriSmall(gpu.shaders, "studio.exr"));
        SceneDescription s = bareScene();
        s.options.msaaSamples = 1;
        s.material.baseColor = glm::vec3(0.9f, 0.7f, 0.5f);
        s.material.metallic = 1.0f;
        s.material.roughness = 0.9f;
        const HdrFrame isotropic = renderHdr(gpu.renderer, s, kSize, kSize);
        QVERIFY(gpu.renderer.lastFrame().shaderKey.find("MATERIAL_ANISOTROPY") == std::string::npos);
        s.material.anisotropy = 1e-4f;
        const HdrFrame anisotropic = renderHdr(gpu.renderer, s, kSize, kSize);
        QVERIFY(gpu.renderer.lastFrame().shaderKey.find("MATERIAL_ANISOTROPY") != std::string::npos);
        double worst = 0.0, peak = 0.0;
        for (size_t i = 0; i < isotropic.rgb.size(); ++i) {
            worst = std::max(worst, double(std::abs(isotropic.rgb[i] - anisotropic.rgb[i])));
            peak = std::max(peak, double(isotropic.rgb[i]));
        }
        qInfo("strength 0 against 1e-4, roughness 0.9: worst difference %.2e of a peak %.3f", worst, peak);
        QVERIFY(peak > 0.05);
        // Measured 2.4e-4; looking along the bent R alone, the anisotropic program was 0.23 off (a peak of 0.58).
        QVERIFY(worst < 0.01 * peak);
    }

    // The real-time frame against the reference mode (true anisotropic BRDF, visible normals of the
    // stretched GGX, its own albedo's compensation): RMS printed and bounded at ~1.3 times the measured
    // value (docs/lobe-anisotropy.md), with the isotropic metal as the yardstick. In the constant
    // environment the bound is on the relative RMS (the bent normal changes nothing there: what is left
    // is the LUT stand-in's albedo); in the studio HDRI on the absolute RMS, because a metal mirrors
    // the studio's near-black walls, where a relative error means nothing (5.3 for the isotropic one).
    // The sampled rows shade the lobe by its own visible normals (RenderOptions::sampledSpecular): measured
    // 0.0143, 0.207, 0.464 and 0.078 against the bent normal's 0.0391, 0.519, 1.059 and 0.098.
    void referenceRms_data()
    {
        QTest::addColumn<float>("strength");
        QTest::addColumn<float>("roughness");
        QTest::addColumn<bool>("studio");
        QTest::addColumn<bool>("sampled"); // RenderOptions::sampledSpecular: the lobe's own visible normals
        QTest::addColumn<double>("bound");
        QTest::newRow("isotropic r=0.3 constant") << 0.0f << 0.3f << false << false << 0.015;
        QTest::newRow("s=0.8 r=0.3 constant") << 0.8f << 0.3f << false << false << 0.05;
        QTest::newRow("isotropic r=0.3 studio") << 0.0f << 0.3f << true << false << 0.82;
        QTest::newRow("s=0.8 r=0.3 studio") << 0.8f << 0.3f << true << false << 0.7;
        QTest::newRow("isotropic r=0.1 studio") << 0.0f << 0.1f << true << false << 0.96;
        QTest::newRow("s=1 r=0.1 studio") << 1.0f << 0.1f << true << false << 1.4;
        QTest::newRow("isotropic r=0.7 studio") << 0.0f << 0.7f << true << false << 0.09;
        QTest::newRow("s=0.8 r=0.7 studio") << 0.8f << 0.7f << true << false << 0.13;
        QTest::newRow("s=0.8 r=0.3 constant sampled") << 0.8f << 0.3f << false << true << 0.019;
        QTest::newRow("s=0.8 r=0.3 studio sampled") << 0.8f << 0.3f << true << true << 0.27;
        QTest::newRow("s=1 r=0.1 studio sampled") << 1.0f << 0.1f << true << true << 0.6;
        QTest::newRow("s=0.8 r=0.7 studio sampled") << 0.8f << 0.7f << true << true << 0.10;
    }
    void referenceRms()
    {
        QFETCH(float, strength);
        QFETCH(float, roughness);
        QFETCH(bool, studio);
        QFETCH(bool, sampled);
        QFETCH(double, bound);
        HeadlessRenderer gpu(studio ? nullptr : makeConstantEnvironment(glm::vec3(1.0f)));
        if (studio)
            gpu.renderer.setEnvironment(bakeShippedHdriSmall(gpu.shaders, "studio.exr"));
        SceneDescription s = bareScene();
        s.options.msaaSamples = 1;
        s.options.multiScatter = true;
        s.material.baseColor = glm::vec3(0.9f, 0.7f, 0.5f);
        s.material.metallic = 1.0f;
        s.material.roughness = roughness;
        s.material.anisotropy = strength;
        s.options.sampledSpecular = sampled;
        ReferenceRenderer reference(gpu.shaders, gpu.renderer);
        ReferenceSettings settings = reference.settings();
        settings.maxSamplesPerPixel = 256;
        reference.setSettings(settings);
        while (reference.wantsMoreFrames(s, kSize, kSize))
            reference.render(s, RenderTarget{0, kSize, kSize});
        const ReferenceStats st = reference.stats();
        qInfo("anisotropy %.1f roughness %.1f, %s%s: RMS %.5f, relative RMS %.4f over %.0f px (%d spp)",
              double(strength), double(roughness), studio ? "studio" : "constant", sampled ? ", sampled" : "",
              st.rmsDifference, st.rmsRelativeDifference, st.objectPixels, st.samplesPerPixel);
        QVERIFY(st.objectPixels > 0.1 * kSize * kSize);
        QVERIFY(std::isfinite(st.rmsDifference));
        const double measured = studio ? st.rmsDifference : st.rmsRelativeDifference;
        QVERIFY2(measured < bound, qPrintable(QString::number(measured)));
    }
};

QTEST_GUILESS_MAIN(AnisotropyTest)
#include "test_anisotropy.moc"
