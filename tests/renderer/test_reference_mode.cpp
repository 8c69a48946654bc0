// Reference mode (issue 7): the Monte Carlo environment estimate against CPU integrals of the same
// BRDF (white furnace, a smooth coloured environment), the difference view where the split-sum is
// exact and where it is known to err, restarts of the accumulation, the cap, and error against run
// time. Numbers are printed for the report; nothing here asserts a time.
#include "math/cube_map.h"
#include "math/sampling.h"
#include "math/reference_environment_sampling.h"
#include "math/reference_heatmap.h"
#include "render/reference_renderer.h"
#include "math/reference_sampling.h"
#include "scene/camera.h"
#include "support/headless_renderer.h"
#include "support/test_environments.h"
#include "support/test_scenes.h"
#include "support/test_support.h"

#include <QTest>

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <optional>

using namespace lookbench;
using namespace lookbench::test;

namespace {
constexpr int kSize = 48;

// A pixel of the unit sphere at the origin: the analytic normal and view at the pixel centre.
struct SurfacePoint {
    int x = 0, y = 0; // rows from the top
    glm::dvec3 N, V;
};

std::optional<SurfacePoint> spherePoint(const SceneDescription& scene, int width, int height, int x, int y)
{
    const glm::mat4 viewProj = projectionMatrix(scene.camera, float(width) / float(height)) * viewMatrix(scene.camera);
    const glm::dmat4 inv = glm::inverse(glm::dmat4(viewProj));
    const double ndcX = (double(x) + 0.5) / double(width) * 2.0 - 1.0;
    const double ndcY = 1.0 - (double(y) + 0.5) / double(height) * 2.0;
    glm::dvec4 nearP = inv * glm::dvec4(ndcX, ndcY, -1.0, 1.0), farP = inv * glm::dvec4(ndcX, ndcY, 1.0, 1.0);
    const glm::dvec3 o = glm::dvec3(nearP) / nearP.w;
    const glm::dvec3 d = glm::normalize(glm::dvec3(farP) / farP.w - o);
    const double b = glm::dot(o, d), c = glm::dot(o, o) - 1.0, disc = b * b - c;
    if (disc <= 0.0)
        return std::nullopt;
    const glm::dvec3 p = o + d * (-b - std::sqrt(disc));
    return SurfacePoint{x, y, glm::normalize(p), -d};
}

reference::ReferenceSurface surfaceOf(const Material& m)
{
    reference::ReferenceSurface s;
    const glm::dvec3 base(m.baseColor);
    const double r0 = (m.ior - 1.0) / (m.ior + 1.0);
    s.f0 = glm::mix(glm::dvec3(r0 * r0), base, double(m.metallic));
    s.diffuseColor = base * (1.0 - double(m.metallic));
    s.perceptualRoughness = std::clamp(double(m.roughness), 0.03, 1.0);
    return s;
}

// Integral of f(v, l) NdotL under radiance 1 (the white furnace) by stratified quadrature of each
// lobe in the measure it is sampled in: GGX half vectors (math/sampling.h, the NDF, not the
// visible normals the GPU uses) for the specular, cosine directions for the diffuse.
glm::dvec3 furnaceIntegral(const reference::ReferenceSurface& s, const glm::dvec3& N, const glm::dvec3& V)
{
    constexpr int kGrid = 512;
    glm::dvec3 t, b;
    sampling::orthonormalBasis(N, &t, &b);
    const double NdotV = std::clamp(glm::dot(N, V), 1e-4, 1.0);
    const double alpha = s.perceptualRoughness * s.perceptualRoughness;
    glm::dvec3 spec(0.0), diff(0.0);
    for (int i = 0; i < kGrid; ++i)
        for (int j = 0; j < kGrid; ++j) {
            const glm::dvec2 xi((i + 0.5) / kGrid, (j + 0.5) / kGrid);
            const glm::dvec3 h = sampling::importanceSampleGgx(xi, alpha);
            const glm::dvec3 H = h.x * t + h.y * b + h.z * N;
            const glm::dvec3 L = glm::reflect(-V, H);
            const double NdotL = glm::dot(N, L), VdotH = glm::dot(V, H);
            if (NdotL > 0.0 && VdotH > 0.0) {
                // f NdotL / pdf(L), pdf(L) = D NdotH / (4 VdotH)
                const double G = brdf::geometrySmith(NdotV, NdotL, brdf::smithKIbl(s.perceptualRoughness));
                spec += brdf::fresnelSchlick(VdotH, s.f0) * G * VdotH / (h.z * NdotV);
            }
            const glm::dvec3 l = reference::cosineSampleHemisphere(xi);
            const glm::dvec3 Ld = l.x * t + l.y * b + l.z * N;
            diff += glm::dvec3(1.0) - brdf::fresnelSchlick(glm::dot(V, glm::normalize(Ld + V)), s.f0);
        }
    const double n = double(kGrid) * kGrid;
    return spec * s.specularCompensation / n + diff * s.diffuseColor / n;
}

glm::vec3 pixel(const std::vector<float>& rgb, int width, int x, int y)
{
    const size_t i = (size_t(y) * size_t(width) + size_t(x)) * 3;
    return {rgb[i], rgb[i + 1], rgb[i + 2]};
}

SceneDescription referenceScene()
{
    SceneDescription s = bareScene();
    s.options.msaaSamples = 1; // the tests read single pixels: no edge blending
    s.options.multiScatter = false;
    s.material.baseColor = glm::vec3(1.0f);
    return s;
}

// A copper mirror with multiple scattering: in a constant environment the split sum is exact for it.
SceneDescription copperMirrorScene()
{
    SceneDescription s = referenceScene();
    s.options.multiScatter = true;
    s.material.metallic = 1.0f;
    s.material.roughness = 0.0f;
    s.material.baseColor = glm::vec3(0.95f, 0.64f, 0.54f);
    return s;
}

// Renders frames until `spp` samples per pixel are in the mean.
void accumulate(ReferenceRenderer& reference, const SceneDescription& scene, int spp, int size = kSize)
{
    ReferenceSettings settings = reference.settings();
    settings.maxSamplesPerPixel = spp;
    reference.setSettings(settings);
    while (reference.wantsMoreFrames(scene, size, size))
        reference.render(scene, RenderTarget{0, size, size});
}

// Radiance a + b dot(d, w) in the environment's frame, RGBA32F (no half rounding), 32^2 faces.
struct LinearEnvironment {
    glm::dvec3 a{0.6, 0.5, 0.4}, b{0.4, 0.3, 0.35};
    glm::dvec3 d = glm::normalize(glm::dvec3(1.0, 2.0, 0.5));
    int size = 32;
    glm::dvec3 radiance(const glm::dvec3& w) const { return a + b * glm::dot(d, w); }
};

std::shared_ptr<EnvironmentMaps> makeLinearEnvironment(const LinearEnvironment& e)
{
    auto env = std::make_shared<EnvironmentMaps>();
    env->environment = gl::createTexture(GL_TEXTURE_CUBE_MAP);
    glTextureStorage2D(env->environment.id(), 1, GL_RGBA32F, e.size, e.size);
    std::vector<float> texels(size_t(e.size) * size_t(e.size) * 4);
    for (int face = 0; face < 6; ++face) {
        for (int y = 0; y < e.size; ++y)
            for (int x = 0; x < e.size; ++x) {
                const glm::dvec3 L = e.radiance(cubeTexelDirection(face, x, y, e.size));
                float* t = &texels[(size_t(y) * size_t(e.size) + size_t(x)) * 4];
                t[0] = float(L.r), t[1] = float(L.g), t[2] = float(L.b), t[3] = 1.0f;
            }
        glTextureSubImage3D(env->environment.id(), 0, 0, 0, face, e.size, e.size, 1, GL_RGBA, GL_FLOAT, texels.data());
    }
    glTextureParameteri(env->environment.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTextureParameteri(env->environment.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    env->irradiance = faceCube(4, 1, FaceColours{}, 0.0f);
    env->prefiltered = faceCube(4, 1, FaceColours{}, 0.0f);
    env->environmentSize = e.size;
    env->prefilterSize = 4;
    env->prefilterLevels = 1;
    env->irradianceSize = 4;
    env->sourceName = "linear";
    return env;
}

// The environment integral of one pixel on the CPU over the source texels read back from the GPU
// (level 0, all six faces), each texel split into 4 x 4 directions for the BRDF.
glm::dvec3 texelIntegral(GLuint cube, int size, const reference::ReferenceSurface& s, const SurfacePoint& p,
                         const glm::dmat3& envToWorld, double scale)
{
    std::vector<float> texels(size_t(size) * size_t(size) * 6 * 4);
    glGetTextureImage(cube, 0, GL_RGBA, GL_FLOAT, GLsizei(texels.size() * sizeof(float)), texels.data());
    constexpr int kSub = 4;
    glm::dvec3 sum(0.0);
    for (int face = 0; face < 6; ++face)
        for (int y = 0; y < size; ++y)
            for (int x = 0; x < size; ++x) {
                const float* t = &texels[((size_t(face) * size_t(size) + size_t(y)) * size_t(size) + size_t(x)) * 4];
                const glm::dvec3 L(t[0], t[1], t[2]);
                glm::dvec3 f(0.0);
                for (int sy = 0; sy < kSub; ++sy)
                    for (int sx = 0; sx < kSub; ++sx) {
                        const glm::dvec3 dir = glm::normalize(cubeFaceDirection(
                            face, (x + (sx + 0.5) / kSub) / size, (y + (sy + 0.5) / kSub) / size));
                        f += reference::referenceBrdfCosine(s, p.N, p.V, envToWorld * dir);
                    }
                sum += L * f / double(kSub * kSub) * cubeTexelSolidAngle(x, y, size);
            }
    return sum * scale;
}

double rmsBetween(const std::vector<float>& a, const std::vector<float>& b)
{
    double s = 0.0;
    for (size_t i = 0; i < a.size(); ++i)
        s += (double(a[i]) - b[i]) * (double(a[i]) - b[i]);
    return std::sqrt(s / double(std::max<size_t>(a.size(), 1)));
}
} // namespace

class ReferenceModeTest : public QObject {
    Q_OBJECT
    std::unique_ptr<HeadlessContext> m_context;

private slots:
    void initTestCase() { m_context = requireContext(); }

    // (1) Constant radiance 1: the mean after 1024 spp equals the CPU integral of the same BRDF at
    // each pixel's normal and view.
    void whiteFurnaceMatchesCpuIntegral_data()
    {
        QTest::addColumn<float>("metallic");
        QTest::addColumn<float>("roughness");
        for (float metallic : {0.0f, 1.0f})
            for (float roughness : {0.2f, 0.5f, 1.0f})
                QTest::addRow("%s r=%.1f", metallic > 0 ? "metal" : "dielectric", double(roughness))
                    << metallic << roughness;
    }
    void whiteFurnaceMatchesCpuIntegral()
    {
        QFETCH(float, metallic);
        QFETCH(float, roughness);
        HeadlessRenderer gpu(makeConstantEnvironment(glm::vec3(1.0f)));
        ReferenceRenderer reference(gpu.shaders, gpu.renderer);
        SceneDescription scene = referenceScene();
        scene.material.metallic = metallic;
        scene.material.roughness = roughness;
        accumulate(reference, scene, 1024);
        QCOMPARE(reference.stats().samplesPerPixel, 1024);
        int w = 0, h = 0;
        const std::vector<float> mean = reference.readReferencePixels(&w, &h);
        const auto s = surfaceOf(scene.material);
        double worst = 0.0;
        int checked = 0;
        // Pixels from the centre toward the rim: NdotV from 1 down to grazing.
        for (int x : {24, 28, 31, 33, 34}) {
            const auto p = spherePoint(scene, w, h, x, 24);
            if (!p)
                continue;
            const glm::dvec3 expected = furnaceIntegral(s, p->N, p->V);
            const glm::vec3 got = pixel(mean, w, x, 24);
            worst = std::max(worst, std::abs(double(got.g) - expected.g));
            qInfo("furnace m=%.0f r=%.1f NdotV %.3f: gpu %.5f cpu %.5f", double(metallic), double(roughness),
                  glm::dot(p->N, p->V), double(got.g), expected.g);
            ++checked;
        }
        QVERIFY(checked >= 4);
        // Specular samples below the horizon weigh 0, the rest ~1: at 256 spp a rough metal's pixel
        // scattered by 1.1e-2 (measured), so 1024 spp leave ~5e-3; the 64-segment tessellation moves
        // normals by ~1e-3 and fp16 frames round by 5e-4. 1.5e-2 still catches a missing F or G term
        // (the furnace values above span 0.3 to 1).
        QVERIFY2(worst < 1.5e-2, qPrintable(QString("worst %1").arg(worst)));
    }

    // A white metal with the multiple-scattering compensation keeps all the energy: 1 within the
    // accuracy of the LUT's E_ss (its 1 / Ess scaling is what compensates).
    void whiteFurnaceMetalWithCompensationIsOne()
    {
        HeadlessRenderer gpu(makeConstantEnvironment(glm::vec3(1.0f)));
        ReferenceRenderer reference(gpu.shaders, gpu.renderer);
        SceneDescription scene = referenceScene();
        scene.options.multiScatter = true;
        scene.material.metallic = 1.0f;
        scene.material.roughness = 1.0f;
        accumulate(reference, scene, 256);
        int w = 0, h = 0;
        const std::vector<float> mean = reference.readReferencePixels(&w, &h);
        const glm::vec3 centre = pixel(mean, w, 24, 24);
        qInfo("furnace rough metal compensated: %.5f", double(centre.g));
        QVERIFY2(std::abs(centre.g - 1.0f) < 1.5e-2f, qPrintable(QString::number(centre.g)));
    }

    // (2) A coloured, rotated, scaled environment: the mean at chosen pixels equals the CPU sum over
    // the environment's base-level texels of L f NdotL dOmega.
    void estimatorIsUnbiasedAgainstTexelQuadrature_data()
    {
        QTest::addColumn<float>("metallic");
        QTest::addColumn<float>("roughness");
        QTest::addRow("dielectric r=0.6") << 0.0f << 0.6f;
        QTest::addRow("metal r=0.4") << 1.0f << 0.4f;
    }
    void estimatorIsUnbiasedAgainstTexelQuadrature()
    {
        QFETCH(float, metallic);
        QFETCH(float, roughness);
        HeadlessRenderer gpu;
        const LinearEnvironment e;
        const auto env = makeLinearEnvironment(e);
        gpu.renderer.setEnvironment(env);
        ReferenceRenderer reference(gpu.shaders, gpu.renderer);
        SceneDescription scene = referenceScene();
        scene.material.baseColor = glm::vec3(0.9f, 0.6f, 0.3f);
        scene.material.metallic = metallic;
        scene.material.roughness = roughness;
        scene.environment.rotationDegrees = 30.0f;
        scene.environment.intensity = 1.5f;
        accumulate(reference, scene, 512);
        int w = 0, h = 0;
        const std::vector<float> mean = reference.readReferencePixels(&w, &h);
        // The environment is rotated by +30 degrees about +Y: a texel's direction is seen rotated so.
        const glm::dmat3 envToWorld(glm::rotate(glm::dmat4(1.0), glm::radians(30.0), glm::dvec3(0, 1, 0)));
        double worst = 0.0;
        for (auto [x, y] : {std::pair{24, 24}, std::pair{18, 20}, std::pair{30, 28}, std::pair{33, 24}}) {
            const auto p = spherePoint(scene, w, h, x, y);
            QVERIFY(p.has_value());
            const glm::dvec3 expected = texelIntegral(env->environment.id(), e.size, surfaceOf(scene.material), *p,
                                                      envToWorld, 1.5);
            const glm::vec3 got = pixel(mean, w, x, y);
            for (int c = 0; c < 3; ++c)
                worst = std::max(worst, std::abs(double(got[c]) - expected[c]) / expected[c]);
            qInfo("(%d,%d) NdotV %.3f: gpu (%.4f %.4f %.4f) cpu (%.4f %.4f %.4f)", x, y, glm::dot(p->N, p->V),
                  double(got.r), double(got.g), double(got.b), expected.r, expected.g, expected.b);
        }
        // A smooth environment keeps the estimator's variance low: 512 samples leave well under 1 %
        // standard error; bilinear filtering of the base level against the texel sum and the
        // tessellated normal add a few 1e-3. 2 % would still catch a wrong rotation or lobe.
        QVERIFY2(worst < 2e-2, qPrintable(QString("worst relative %1").arg(worst)));
        // The CPU twin of the shader's estimator lands on the same integral (same rotation, more samples).
        const auto p = spherePoint(scene, w, h, 24, 24);
        const glm::dvec3 twin = reference::estimateEnvironmentLighting(
            surfaceOf(scene.material), p->N, p->V, 1u << 16, reference::cranleyPattersonRotation(24, 23, 0),
            [&](const glm::dvec3& world) { return e.radiance(glm::transpose(envToWorld) * world) * 1.5; });
        const glm::dvec3 expected =
            texelIntegral(env->environment.id(), e.size, surfaceOf(scene.material), *p, envToWorld, 1.5);
        QVERIFY2(std::abs(twin.g - expected.g) / expected.g < 5e-3,
                 qPrintable(QString("twin %1 quadrature %2").arg(twin.g).arg(expected.g)));
    }

    // (3) Where the split-sum is exact (a mirror of a constant environment) the difference is ~0;
    // a rough dielectric seen at grazing angles under the sunset HDRI is where it errs.
    void differenceIsZeroWhereSplitSumIsExact()
    {
        HeadlessRenderer gpu(makeConstantEnvironment(glm::vec3(1.0f)));
        ReferenceRenderer reference(gpu.shaders, gpu.renderer);
        SceneDescription scene = copperMirrorScene();
        accumulate(reference, scene, 512);
        const ReferenceStats& st = reference.stats();
        qInfo("mirror, constant environment: RMS %.5f, relative RMS %.5f over %.0f pixels", st.rmsDifference,
              st.rmsRelativeDifference, st.objectPixels);
        QVERIFY(st.objectPixels > 0.1 * kSize * kSize);
        int w = 0, h = 0;
        const auto mean = reference.readReferencePixels(&w, &h);
        const auto realtime = reference.readRealtimePixels(nullptr, nullptr);
        // Away from the rim the two agree to the BRDF LUT's accuracy: its (A, B) at r = 0.03 against
        // the exact Fresnel integral differ by up to 1.5 % at NdotV = 0.5 (measured), 0.1 % above 0.7.
        double worstInterior = 0.0, signedSum = 0.0;
        int interior = 0;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                const auto p = spherePoint(scene, w, h, x, y);
                if (!p || glm::dot(p->N, p->V) <= 0.7)
                    continue;
                const double e = relativeLuminanceError(pixel(realtime, w, x, y), pixel(mean, w, x, y));
                worstInterior = std::max(worstInterior, std::abs(e));
                signedSum += e;
                ++interior;
            }
        qInfo("mirror, constant environment, NdotV > 0.7: mean relative error %+.5f, worst %.5f (%d px)",
              signedSum / interior, worstInterior, interior);
        // The mean is the bias: the split-sum is exact here, so ~0. Per pixel, the estimator's noise
        // is left: cosine and environment samples that land in the lobe's tail are rare and heavy
        // (measured worst 2.1 % at 64 spp, 0.6 % at 512: falling as 1 / sqrt(n), so noise, not bias).
        QVERIFY2(std::abs(signedSum / interior) < 1e-3, qPrintable(QString::number(signedSum / interior)));
        QVERIFY2(worstInterior < 1.5e-2, qPrintable(QString::number(worstInterior)));
        // The rim too: F0 A + F90 B is the LUT's own integral of the reference's Fresnel, so the
        // whole sphere agrees to the estimator's noise (measured 0.0013 relative RMS).
        QVERIFY2(st.rmsRelativeDifference < 0.005, qPrintable(QString::number(st.rmsRelativeDifference)));
        // Sky pixels are the same image in both.
        QCOMPARE(pixel(mean, w, 1, 1), pixel(realtime, w, 1, 1));
    }

    // The ground plane seen at grazing, a common look-dev view: a rough, nearly black dielectric
    // (the diffuse lobe, which both get about right, would hide the specular error) under sunset.exr.
    void roughDielectricAtGrazingIsNearTheReference()
    {
        HeadlessRenderer gpu;
        gpu.renderer.setEnvironment(bakeShippedHdriSmall(gpu.shaders, "sunset.exr"));
        ReferenceRenderer reference(gpu.shaders, gpu.renderer);
        SceneDescription scene = referenceScene();
        scene.options.multiScatter = true;
        scene.material.baseColor = glm::vec3(0.02f);
        scene.material.roughness = 0.8f;
        scene.objects.showSphere = false;
        scene.objects.showPlane = true;
        scene.objects.planeTransform.scale = glm::vec3(40.0f, 1.0f, 40.0f);
        scene.camera.pitchDegrees = 4.0f; // the camera 0.42 above the plane
        scene.camera.target = glm::vec3(0.0f, -1.0f, 0.0f);
        scene.camera.distance = 6.0f;
        accumulate(reference, scene, 256);
        const ReferenceStats grazing = reference.stats();
        qInfo("rough dielectric at grazing, sunset: RMS %.5f, relative RMS %.4f over %.0f pixels",
              grazing.rmsDifference, grazing.rmsRelativeDifference, grazing.objectPixels);
        QVERIFY(grazing.objectPixels > 0.2 * kSize * kSize);
        int w = 0, h = 0;
        const auto mean = reference.readReferencePixels(&w, &h);
        const auto realtime = reference.readRealtimePixels(nullptr, nullptr);
        // Rows 20..26 are the plane just below the horizon, NdotV 0.017..0.11. The split sum's lobe
        // (N = V = R, no clipping by the horizon) is darker there than the true one: measured -11 %
        // (a CPU integration of the same lobe over sunset.exr gives -15 % at NdotV 0.03..0.1, and
        // -34 % looking along R instead of the dominant direction). The roughness-aware Fresnel the
        // real-time path once had made it +69 %, relative RMS 0.42.
        double sum = 0.0;
        int n = 0;
        for (int y = 20; y <= 26; ++y)
            for (int x = 0; x < w; ++x, ++n)
                sum += relativeLuminanceError(pixel(realtime, w, x, y), pixel(mean, w, x, y));
        qInfo("mean relative error of the most grazing rows: %+.3f", sum / n);
        QVERIFY2(sum / n > -0.2 && sum / n < 0.0, qPrintable(QString::number(sum / n)));
        QVERIFY2(grazing.rmsRelativeDifference < 0.15, qPrintable(QString::number(grazing.rmsRelativeDifference)));
    }

    // The editor's frame budget (ReferenceSettings::frameBudgetMs): a pass split into bands of rows,
    // one per render(), each band a tile of the same image. A budget of almost nothing makes every
    // band the smallest, 8 rows, after a first of 32; rows no band has reached show the real-time
    // frame; the passes end where whole frames would (a mirror in a constant environment, where the
    // split sum is exact: the mean matches the real-time frame to the estimator's noise).
    void bandsOfRowsUnderAFrameBudget()
    {
        HeadlessRenderer gpu(makeConstantEnvironment(glm::vec3(1.0f)));
        ReferenceRenderer reference(gpu.shaders, gpu.renderer);
        SceneDescription scene = copperMirrorScene();
        ReferenceSettings settings;
        settings.frameBudgetMs = 1e-6;
        settings.maxSamplesPerPixel = 64; // 8 passes of 8
        reference.setSettings(settings);
        const RenderTarget target{0, kSize, kSize};
        reference.render(scene, target);
        QCOMPARE(reference.stats().lastRows, 32);
        QCOMPARE(reference.stats().samplesPerPixel, 0);
        QCOMPARE(reference.stats().passProgress, 32.0 / kSize);
        int w = 0, h = 0;
        auto mean = reference.readReferencePixels(&w, &h);
        auto realtime = reference.readRealtimePixels(nullptr, nullptr);
        // Rows from the top: 0..31 have their first samples, 32..47 are still the real-time frame.
        double bandDifference = 0.0;
        for (int x = 0; x < w; ++x) {
            QCOMPARE(pixel(mean, w, x, 40), pixel(realtime, w, x, 40));
            bandDifference += glm::length(pixel(mean, w, x, 20) - pixel(realtime, w, x, 20));
        }
        QVERIFY(bandDifference > 0.0); // sampled, so not the real-time frame bit for bit
        int calls = 1;
        while (reference.wantsMoreFrames(scene, kSize, kSize)) {
            reference.render(scene, target);
            QCOMPARE(reference.stats().lastRows, 8);
            ++calls;
        }
        // The first pass in 32 + 8 + 8 rows, the other seven in six bands each.
        QCOMPARE(calls, 3 + 7 * 6);
        QCOMPARE(reference.stats().samplesPerPixel, 64);
        QCOMPARE(reference.stats().frames, 8);
        QCOMPARE(reference.stats().passProgress, 0.0);
        const double banded = reference.stats().rmsRelativeDifference;
        // The same samples per pixel in whole frames, for the noise a 64-spp mean has here.
        settings.frameBudgetMs = 0.0;
        reference.setSettings(settings);
        reference.reset();
        accumulate(reference, scene, 64);
        const double whole = reference.stats().rmsRelativeDifference;
        qInfo("mirror, constant environment, 64 spp: relative RMS %.5f in bands of rows, %.5f in whole frames", banded,
              whole);
        QVERIFY2(banded < 0.005, qPrintable(QString::number(banded)));
        QVERIFY2(banded < 2.0 * whole + 1e-3, qPrintable(QString::number(banded)));
        // A change mid-pass restarts at the top: its first band is the measured size, 8 rows.
        settings.frameBudgetMs = 1e-6;
        settings.maxSamplesPerPixel = 128;
        reference.setSettings(settings);
        reference.render(scene, target);
        reference.render(scene, target);
        QCOMPARE(reference.stats().passProgress, 16.0 / kSize);
        scene.material.roughness = 0.5f;
        reference.render(scene, target);
        QCOMPARE(reference.stats().samplesPerPixel, 0);
        QCOMPARE(reference.stats().passProgress, 8.0 / kSize);
    }

    // The editor's default scene (studio HDRI, grey sphere, point light, 4x MSAA): converges to about
    // the real-time image, the split-sum's error on a smooth sphere being a few percent.
    void defaultSceneConvergesNearRealTime()
    {
        HeadlessRenderer gpu;
        gpu.renderer.setEnvironment(bakeShippedHdriSmall(gpu.shaders, "studio.exr"));
        ReferenceRenderer reference(gpu.shaders, gpu.renderer);
        ReferenceSettings settings;
        settings.samplesPerFrame = 32;
        reference.setSettings(settings);
        SceneDescription scene;
        scene.objects.showModel = false;
        double relativeRms = 0.0;
        for (int spp : {32, 256}) {
            accumulate(reference, scene, spp, 96);
            const ReferenceStats& st = reference.stats();
            relativeRms = st.rmsRelativeDifference;
            qInfo("studio default scene, %d spp: RMS %.4f, relative RMS %.4f over %.0f px, %.1f ms total", spp,
                  st.rmsDifference, st.rmsRelativeDifference, st.objectPixels, st.totalMs);
        }
        const auto mean = reference.readReferencePixels(nullptr, nullptr);
        const auto realtime = reference.readRealtimePixels(nullptr, nullptr);
        glm::dvec3 a(0.0), b(0.0);
        for (int y = 36; y < 60; ++y)
            for (int x = 36; x < 60; ++x) {
                a += glm::dvec3(pixel(mean, 96, x, y));
                b += glm::dvec3(pixel(realtime, 96, x, y));
            }
        qInfo("sphere centre mean: reference (%.4f %.4f %.4f) real-time (%.4f %.4f %.4f)", a.r / 576, a.g / 576,
              a.b / 576, b.r / 576, b.g / 576, b.b / 576);
        // The split-sum is within a few percent on a smooth grey sphere (measured -2.9 % in green).
        QVERIFY2(std::abs(a.g / b.g - 1.0) < 0.06, qPrintable(QString::number(a.g / b.g)));
        // The studio's small bright softboxes: with BRDF sampling alone the relative RMS was 1.07 at
        // 256 spp (measured), sampling the environment's luminance brings it to ~0.13 (what is left
        // is mostly the split-sum's own error). 0.3 fails if the environment technique is lost.
        QVERIFY2(relativeRms < 0.3, qPrintable(QString::number(relativeRms)));
    }

    // The environment distribution is a density over directions: it integrates to 1 over the
    // sphere, and a bright texel gets its luminance share (plus the uniform floor).
    void environmentDistributionIsNormalised()
    {
        constexpr int n = 8;
        std::vector<float> rgba(size_t(6 * n * n * 4), 0.1f);
        const size_t bright = size_t(2 * n * n + 3 * n + 5); // a texel of +Y
        for (int c = 0; c < 3; ++c)
            rgba[bright * 4 + size_t(c)] = 1000.0f;
        const reference::EnvironmentDistribution d = reference::buildEnvironmentDistribution(rgba, n);
        QCOMPARE(int(d.cdf.size()), 6 * n * n);
        QCOMPARE(d.cdf.back(), 1.0f);
        double integral = 0.0, brightShare = 0.0;
        constexpr int kSub = 8;
        for (int face = 0; face < 6; ++face)
            for (int y = 0; y < n; ++y)
                for (int x = 0; x < n; ++x) {
                    const size_t i = size_t(face * n * n + y * n + x);
                    double texel = 0.0;
                    for (int sy = 0; sy < kSub; ++sy)
                        for (int sx = 0; sx < kSub; ++sx) {
                            const glm::dvec3 w = glm::normalize(cubeFaceDirection(
                                face, (x + (sx + 0.5) / kSub) / n, (y + (sy + 0.5) / kSub) / n));
                            const glm::dvec3 a = glm::abs(w);
                            const double major = std::max({a.x, a.y, a.z});
                            // The exact solid angle of the sub-cell, against the Jacobian |m|^3.
                            texel += d.areaDensity[i] / (major * major * major) *
                                     cubeTexelSolidAngle(x * kSub + sx, y * kSub + sy, n * kSub);
                        }
                    integral += texel;
                    if (i == bright)
                        brightShare = texel;
                }
        qInfo("environment pdf integral %.6f, bright texel share %.4f", integral, brightShare);
        // 8 x 8 sub-directions per texel integrate the 1 / |m|^3 Jacobian to ~1e-4.
        QVERIFY2(std::abs(integral - 1.0) < 1e-3, qPrintable(QString::number(integral)));
        // Its luminance is ~99.5 % of the total; 95 % of the distribution follows luminance.
        QVERIFY2(brightShare > 0.9 && brightShare < 0.96, qPrintable(QString::number(brightShare)));
    }

    // (4) Anything a frame is made of restarts the mean; display settings do not.
    void accumulationRestartsOnSceneChanges()
    {
        HeadlessRenderer gpu(makeConstantEnvironment(glm::vec3(0.5f)));
        ReferenceRenderer reference(gpu.shaders, gpu.renderer);
        ReferenceSettings settings;
        settings.samplesPerFrame = 4;
        reference.setSettings(settings);
        SceneDescription scene = referenceScene();
        const RenderTarget t{0, kSize, kSize};
        for (int i = 0; i < 3; ++i)
            reference.render(scene, t);
        QCOMPARE(reference.stats().samplesPerPixel, 12);
        QCOMPARE(reference.stats().frames, 3);
        scene.display.exposureEV = 1.5f; // display only
        reference.render(scene, t);
        QCOMPARE(reference.stats().samplesPerPixel, 16);
        scene.material.roughness = 0.9f;
        reference.render(scene, t);
        QCOMPARE(reference.stats().samplesPerPixel, 4);
        QCOMPARE(reference.stats().frames, 1);
        reference.render(scene, RenderTarget{0, kSize, kSize / 2}); // size
        QCOMPARE(reference.stats().samplesPerPixel, 4);
        reference.render(scene, RenderTarget{0, kSize, kSize / 2});
        QCOMPARE(reference.stats().samplesPerPixel, 8);
        gpu.renderer.setEnvironment(makeConstantEnvironment(glm::vec3(0.7f))); // environment
        reference.render(scene, RenderTarget{0, kSize, kSize / 2});
        QCOMPARE(reference.stats().samplesPerPixel, 4);
    }

    void accumulationStopsAtTheCap()
    {
        HeadlessRenderer gpu(makeConstantEnvironment(glm::vec3(0.5f)));
        ReferenceRenderer reference(gpu.shaders, gpu.renderer);
        ReferenceSettings settings;
        settings.samplesPerFrame = 8;
        settings.maxSamplesPerPixel = 20;
        reference.setSettings(settings);
        const SceneDescription scene = referenceScene();
        for (int i = 0; i < 6; ++i)
            reference.render(scene, RenderTarget{0, kSize, kSize});
        QCOMPARE(reference.stats().samplesPerPixel, 20); // 8 + 8 + 4
        QCOMPARE(reference.stats().frames, 3);
        QVERIFY(reference.stats().converged);
        QVERIFY(!reference.wantsMoreFrames(scene, kSize, kSize));
    }

    // (5) Error against run time: the mean's RMS distance to a 1024-sample reference falls as the
    // samples grow (glossy metal sphere).
    void errorFallsAsSamplesGrow()
    {
        HeadlessRenderer gpu;
        // Six faces of very different radiance: hard edges the lobes must resolve, no sun whose
        // rare hits would dominate the RMS at every sample count.
        gpu.renderer.setEnvironment(makeFaceEnvironment(sixColours()));
        SceneDescription scene = referenceScene();
        scene.options.multiScatter = true;
        scene.material.metallic = 1.0f;
        scene.material.roughness = 0.35f;
        scene.material.baseColor = glm::vec3(0.9f, 0.7f, 0.5f);
        scene.camera.yawDegrees = 35.0f;
        scene.camera.pitchDegrees = 25.0f;
        ReferenceRenderer truth(gpu.shaders, gpu.renderer);
        ReferenceSettings ts;
        ts.samplesPerFrame = 64;
        truth.setSettings(ts);
        accumulate(truth, scene, 1024);
        const std::vector<float> converged = truth.readReferencePixels(nullptr, nullptr);

        ReferenceRenderer reference(gpu.shaders, gpu.renderer);
        std::vector<double> errors;
        for (int spp : {4, 16, 64, 256}) {
            accumulate(reference, scene, spp);
            const ReferenceStats& st = reference.stats();
            errors.push_back(rmsBetween(reference.readReferencePixels(nullptr, nullptr), converged));
            qInfo("spp %4d  frames %3d  last %.1f ms  total %.1f ms  RMS vs 1024 spp %.5f  RMS vs real-time %.5f",
                  st.samplesPerPixel, st.frames, st.lastFrameMs, st.totalMs, errors.back(), st.rmsDifference);
        }
        // Monte Carlo error falls as 1/sqrt(n): 4x the samples should roughly halve it; 1.5x is asked
        // so a correlated (non-reseeded) sample set, whose error would stall, fails.
        for (size_t i = 1; i < errors.size(); ++i)
            QVERIFY2(errors[i] * 1.5 < errors[i - 1],
                     qPrintable(QString("step %1: %2 -> %3").arg(i).arg(errors[i - 1]).arg(errors[i])));
    }
};

QTEST_GUILESS_MAIN(ReferenceModeTest)
#include "test_reference_mode.moc"
