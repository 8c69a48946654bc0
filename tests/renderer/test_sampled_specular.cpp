// The specular and sheen lobes by filtered importance sampling (RenderOptions::sampledSpecular,
// docs/ibl.md): the GPU's taps against the C++ twins (math/sampled_specular.h) on the sphere's pixels in
// a six-colour environment whose prefiltered mips are known exactly (each face one colour, mixed toward
// the mean by mip), so every tap's direction, footprint and weight is checked; the white furnace (the
// lobe and its compensation keep a white metal at 1); and the option reaching the frame only as a
// permutation.
#include "ibl/sheen_lut.h"
#include "math/cube_map.h"
#include "math/layered_brdf.h"
#include "math/ibl_reference.h"
#include "math/sampled_specular.h"
#include "support/brdf_lut_lookup.h"
#include "support/headless_renderer.h"
#include "support/surface_pixels.h"
#include "support/test_environments.h"
#include "support/test_scenes.h"
#include "support/test_support.h"

#include <QTest>

#include <algorithm>
#include <cmath>

using namespace lookbench;
using namespace lookbench::test;

namespace {
constexpr int kSize = 80;
constexpr int kFaceSize = 16; // makeFaceEnvironment's prefiltered cube

SceneDescription metalSphere(float roughness, bool sampled)
{
    SceneDescription s = bareScene();
    s.options.msaaSamples = 1;
    s.options.multiScatter = true;
    s.options.sampledSpecular = sampled;
    s.environment.background = BackgroundMode::SolidColor;
    s.environment.backgroundColor = glm::vec3(0.0f);
    s.material.baseColor = glm::vec3(0.9f, 0.6f, 0.5f);
    s.material.metallic = 1.0f;
    s.material.roughness = roughness;
    return s;
}

// The GPU's seamless bilinear lookup of one mip of the face cube: texels past a face's edge are the
// neighbouring face's (found through the texel centre's direction).
glm::dvec3 faceCubeLevel(const FaceColours& colours, const glm::dvec3& direction, int level)
{
    const glm::dvec3 mean(averageColour(colours));
    const double blend = std::min(1.0, double(level) / double(kTestPrefilterLevels - 1));
    const int n = std::max(kFaceSize >> level, 1);
    int face = 0;
    double s = 0.0, t = 0.0;
    cubeFaceFromDirection(direction, &face, &s, &t);
    const double x = s * n - 0.5, y = t * n - 0.5;
    const double x0 = std::floor(x), y0 = std::floor(y), fx = x - x0, fy = y - y0;
    glm::dvec3 sum(0.0);
    for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 2; ++i) {
            const int xi = int(x0) + i, yi = int(y0) + j;
            int texelFace = face;
            if (xi < 0 || xi >= n || yi < 0 || yi >= n) {
                double ts = 0.0, tt = 0.0;
                cubeFaceFromDirection(cubeFaceDirection(face, (xi + 0.5) / n, (yi + 0.5) / n), &texelFace, &ts, &tt);
            }
            const double w = (i ? fx : 1.0 - fx) * (j ? fy : 1.0 - fy);
            sum += w * glm::mix(glm::dvec3(colours[size_t(texelFace)]), mean, blend);
        }
    return sum;
}

// iblPrefiltered() of shaders/pbr/ibl.glsl on the face cube: the alpha^2 blend's lod, then trilinear.
glm::dvec3 faceCubePrefiltered(const FaceColours& colours, const glm::dvec3& direction, double roughness)
{
    const double lod = std::clamp(prefilterLod(roughness, kTestPrefilterLevels), 0.0, double(kTestPrefilterLevels - 1));
    const int m = std::min(int(lod), kTestPrefilterLevels - 2);
    const double f = lod - m;
    return glm::mix(faceCubeLevel(colours, direction, m), faceCubeLevel(colours, direction, m + 1), f);
}

struct PixelComparison {
    double rms = 0.0, worst = 0.0;
    int pixels = 0;
};

} // namespace

class SampledSpecularTest : public QObject {
    Q_OBJECT
    std::unique_ptr<HeadlessContext> m_context;

  private slots:
    void initTestCase() { m_context = requireContext(); }

    // Measured (llvmpipe, 80 x 80), roughness 0.2 / 0.5 / 0.9: RMS 0.70 / 0.14 / 0.09 %, worst 8.0 / 1.1 /
    // 0.7 % (a narrow lobe across a face's edge, where the tessellated sphere's interpolated normal
    // moves the taps over the colour step); the split sum's frames are 18-26 % RMS from the twin (so
    // the sampled path is what draws).
    void matchesTheCppTwin()
    {
        const FaceColours colours = sixColours();
        HeadlessRenderer h(makeFaceEnvironment(colours));
        for (const float roughness : {0.2f, 0.5f, 0.9f}) {
            const SceneDescription s = metalSphere(roughness, true);
            const HdrFrame frame = h.renderHdr(s, kSize, kSize);
            QVERIFY(h.renderer.lastFrame().shaderKey.find("SAMPLED_SPECULAR_IBL") != std::string::npos);
            const HdrFrame splitSum = h.renderHdr(metalSphere(roughness, false), kSize, kSize);
            QVERIFY(h.renderer.lastFrame().shaderKey.find("SAMPLED_SPECULAR_IBL") == std::string::npos);
            const glm::dvec3 f0(s.material.baseColor), f90(1.0);
            const double alpha = double(roughness) * double(roughness);
            const PrefilteredLookup lookup = [&](const glm::dvec3& d, double r) {
                return faceCubePrefiltered(colours, d, r);
            };
            PixelComparison sampled, split;
            double sq = 0.0, sqSplit = 0.0;
            for (const SurfacePixel& px : surfacePixels(s, kSize, kSize)) {
                const glm::dvec3 &N = px.N, &V = px.V;
                const double NdotV = px.NdotV;
                if (NdotV < 0.2)
                    continue; // the silhouette: the tessellation's normals, not the shading
                glm::dvec3 t, b;
                sampledSpecularViewFrame(N, V, &t, &b);
                const SampledSpecular lobe =
                    sampledSpecularIbl(N, t, b, V, NdotV, roughness, alpha, alpha, f0, f90, lookup);
                const glm::dvec2 lut = brdfLutAt(NdotV, roughness);
                const glm::dvec3 expected = lobe.radiance * (1.0 + f0 * (1.0 / std::max(lut.x + lut.y, 1e-4) - 1.0));
                const double want = luminance(glm::vec3(expected));
                const double rel = (luminance(frame.at(px.x, px.y)) - want) / want;
                const double relSplit = (luminance(splitSum.at(px.x, px.y)) - want) / want;
                sq += rel * rel;
                sqSplit += relSplit * relSplit;
                sampled.worst = std::max(sampled.worst, std::abs(rel));
                ++sampled.pixels;
            }
            sampled.rms = std::sqrt(sq / std::max(sampled.pixels, 1));
            split.rms = std::sqrt(sqSplit / std::max(sampled.pixels, 1));
            qInfo("roughness %.1f: GPU sampled vs C++ twin over %d pixels: RMS %.4f, worst %.4f (the split sum's "
                  "frame vs the twin: RMS %.4f)",
                  double(roughness), sampled.pixels, sampled.rms, sampled.worst, split.rms);
            QVERIFY(sampled.pixels > 2500);
            QVERIFY2(sampled.rms < 0.01, qPrintable(QString::number(sampled.rms)));
            QVERIFY2(sampled.worst < 0.12, qPrintable(QString::number(sampled.worst)));
            QVERIFY2(split.rms > 4.0 * sampled.rms, qPrintable(QString::number(split.rms))); // the option draws
        }
    }

    // A black dielectric under a white sheen (roughness 0.5 and 0.9, where the sheen is wholly sampled):
    // the base's sampled lobe scaled by the sheen's 1 - E, plus the sheen's taps, against the C++ twins
    // with the GPU's sheen LUT. Measured RMS 0.29 / 0.21 %, worst 1.7 / 1.4 %; the lookup's frames (the
    // split sum and the sheen's irradiance about its dominant direction) are 43-48 % RMS from the twins.
    void sheenMatchesTheCppTwin()
    {
        const FaceColours colours = sixColours();
        HeadlessRenderer h(makeFaceEnvironment(colours));
        int lutSize = 0;
        const std::vector<float>& sheenTable = SheenLut::table(&lutSize);
        const PrefilteredLookup lookup = [&](const glm::dvec3& d, double r) {
            return faceCubePrefiltered(colours, d, r);
        };
        for (const float sheenRoughness : {0.5f, 0.9f}) {
            SceneDescription s = metalSphere(0.4f, true);
            s.material.metallic = 0.0f;
            s.material.baseColor = glm::vec3(0.0f);
            s.material.sheenColor = glm::vec3(1.0f);
            s.material.sheenRoughness = sheenRoughness;
            const HdrFrame frame = h.renderHdr(s, kSize, kSize);
            QVERIFY(h.renderer.lastFrame().shaderKey.find("MATERIAL_SHEEN") != std::string::npos);
            s.options.sampledSpecular = false;
            const HdrFrame lookupFrame = h.renderHdr(s, kSize, kSize);
            const double alpha = 0.4 * 0.4;
            double sq = 0.0, sqLookup = 0.0, worst = 0.0;
            int pixels = 0;
            for (const SurfacePixel& px : surfacePixels(s, kSize, kSize)) {
                if (px.NdotV < 0.2)
                    continue; // the silhouette: the tessellation's normals, not the shading
                glm::dvec3 t, b;
                sampledSpecularViewFrame(px.N, px.V, &t, &b);
                const glm::dvec3 f0(0.04);
                const SampledSpecular base =
                    sampledSpecularIbl(px.N, t, b, px.V, px.NdotV, 0.4, alpha, alpha, f0, glm::dvec3(1.0), lookup);
                const glm::dvec2 lut = brdfLutAt(px.NdotV, 0.4);
                const glm::dvec3 specular = base.radiance * (1.0 + f0 * (1.0 / (lut.x + lut.y) - 1.0));
                const double E = brdf::sampleSheenLut(sheenTable, lutSize, px.NdotV, sheenRoughness);
                const glm::dvec3 sheen = sampledSheenIbl(px.N, t, b, px.V, sheenRoughness, lookup) / std::max(E, 1.0);
                const glm::dvec3 expected = specular * std::max(1.0 - std::min(E, 1.0), 0.0) + sheen;
                const double want = luminance(glm::vec3(expected));
                const double rel = (luminance(frame.at(px.x, px.y)) - want) / want;
                const double relLookup = (luminance(lookupFrame.at(px.x, px.y)) - want) / want;
                sq += rel * rel;
                sqLookup += relLookup * relLookup;
                worst = std::max(worst, std::abs(rel));
                ++pixels;
            }
            const double rms = std::sqrt(sq / std::max(pixels, 1)), rmsLookup = std::sqrt(sqLookup / std::max(pixels, 1));
            qInfo("sheen roughness %.1f: GPU sampled vs C++ twins over %d pixels: RMS %.4f, worst %.4f (the lookup's "
                  "frame: RMS %.4f)",
                  double(sheenRoughness), pixels, rms, worst, rmsLookup);
            QVERIFY(pixels > 2500);
            QVERIFY2(rms < 0.01, qPrintable(QString::number(rms)));
            QVERIFY2(worst < 0.05, qPrintable(QString::number(worst)));
            QVERIFY2(rmsLookup > 3.0 * rms, qPrintable(QString::number(rmsLookup)));
        }
    }

    // A white metal in a white environment reflects it all: the taps' albedo times the compensation
    // 1 / E of the LUT. Measured 0.978-1.004 over the sphere (N.V >= 0.1, roughness 0.05 to 1: the 64
    // taps' albedo against the LUT's, worst at roughness 1 near the silhouette); the anisotropic lobe's
    // compensation is the same taps' albedo, so it is 1 to rounding.
    void whiteFurnace()
    {
        HeadlessRenderer h(makeConstantEnvironment(glm::vec3(1.0f)));
        for (const float anisotropy : {0.0f, 0.9f})
        for (const float roughness : {0.05f, 0.3f, 0.6f, 1.0f}) {
            SceneDescription s = metalSphere(roughness, true);
            s.material.baseColor = glm::vec3(1.0f);
            s.material.anisotropy = anisotropy; // its compensation: the same taps' albedo
            const HdrFrame frame = h.renderHdr(s, kSize, kSize);
            double lo = 1e9, hi = -1e9;
            int pixels = 0;
            for (const SurfacePixel& px : surfacePixels(s, kSize, kSize)) {
                if (px.NdotV < 0.1)
                    continue; // the analytic silhouette lies outside the tessellated one
                const double v = luminance(frame.at(px.x, px.y));
                QVERIFY(std::isfinite(v));
                lo = std::min(lo, v);
                hi = std::max(hi, v);
                ++pixels;
            }
            qInfo("anisotropy %.1f, roughness %.2f: white furnace over %d pixels: %.4f to %.4f", double(anisotropy),
                  double(roughness), pixels, lo, hi);
            QVERIFY(pixels > 3000);
            QVERIFY2(lo > 0.97 && hi < 1.01, qPrintable(QString("%1 %2").arg(lo).arg(hi)));
        }
    }
};

QTEST_MAIN(SampledSpecularTest)
#include "test_sampled_specular.moc"
