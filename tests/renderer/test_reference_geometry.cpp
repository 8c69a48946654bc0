// The reference sees geometry (issue 22), checked against analytic results, not against our own
// output:
//  (a) white furnace (environment radiance 1, no light), a sphere of radius R with its centre h above
//      the ground: at ground distance d from the centre the sphere hides the cosine-weighted fraction
//      R^2 h / d^3 of the sky, so the ground's reference radiance is G0 (1 - R^2 h / d^3), G0 the same
//      ground without the sphere (the albedo, up to the f0 = 0 Fresnel tail of the BRDF). Once with
//      the analytic sphere, once with the sphere as a model's triangles (the GPU BVH traversal).
//  (b) one point light, black environment: ground pixels whose segment to the light crosses the
//      sphere are black, the others are what the punctual BRDF (renderer/math/brdf.h) gives for
//      I cos / r^2.
// Pixel positions come from RayScene (render/ray_scene.h) through the pixel centres (1 sample).
#include "geometry/primitives.h"
#include "math/brdf.h"
#include "render/aov_image.h"
#include "render/ray_scene.h"
#include "render/reference_renderer.h"
#include "scene/camera.h"
#include "support/headless_renderer.h"
#include "support/test_environments.h"
#include "support/test_scenes.h"
#include "support/test_support.h"

#include <QElapsedTimer>
#include <QTest>
#include <QThread>

#include <glm/gtc/matrix_transform.hpp>

#include <atomic>
#include <cmath>
#include <cstdint>

using namespace lookbench;
using namespace lookbench::test;

namespace {
constexpr int kSize = 64;
constexpr float kRadius = 0.5f, kHeight = 0.8f; // sphere radius R and centre height h
constexpr float kAlbedo = 0.5f;

SceneDescription groundScene()
{
    SceneDescription s = sphereOnGround(kRadius, kHeight); // pixel centres, as the RayScene positions
    s.options.multiScatter = false;
    s.material.baseColor = glm::vec3(kAlbedo);
    s.material.metallic = 0.0f;
    s.material.ior = 1.0f; // f0 = 0: the ground is as close to Lambertian as the BRDF gets
    return s;
}

// groundScene() with the model in the sphere's place, in the edited material.
SceneDescription modelGroundScene()
{
    SceneDescription s = groundScene();
    s.objects.showSphere = false;
    s.objects.showModel = true;
    s.objects.applyMaterialToModel = true;
    return s;
}

// The sphere of groundScene() as a model of triangles (64 x 32 facets).
std::shared_ptr<ModelData> sphereModel()
{
    return sphereMeshModel(kRadius, glm::vec3(0.0f, kHeight, 0.0f));
}

std::vector<float> reference(HeadlessRenderer& h, const SceneDescription& scene, int spp)
{
    ReferenceRenderer ref(h.shaders, h.renderer);
    ReferenceSettings settings;
    settings.maxSamplesPerPixel = spp;
    ref.setSettings(settings);
    while (ref.wantsMoreFrames(scene, kSize, kSize))
        ref.render(scene, RenderTarget{0, kSize, kSize});
    int w = 0, hh = 0;
    auto px = ref.readReferencePixels(&w, &hh);
    return px;
}

// World positions of the pixel centres (RGBA, rows from the top, alpha = coverage) of what `scene`
// shows with the sphere always analytic (the ground is exact in both cases).
std::vector<float> positions(const SceneDescription& scene)
{
    SceneDescription s = scene;
    s.objects.showSphere = true;
    return render::renderAov(s, render::RayScene(s, nullptr), render::AovKind::Position, kSize, kSize);
}

glm::vec3 at(const std::vector<float>& rgb, int i)
{
    return glm::vec3(rgb[size_t(i) * 3], rgb[size_t(i) * 3 + 1], rgb[size_t(i) * 3 + 2]);
}

// (a): binned by d, the mean ratio with / without the sphere against 1 - R^2 h / d^3.
void checkFurnace(const std::vector<float>& withSphere, const std::vector<float>& without,
                  const std::vector<float>& pos, double tolerance, double* worstBin)
{
    const glm::vec3 c(0.0f, kHeight, 0.0f);
    constexpr int kBins = 8;
    double sum[kBins] = {}, predicted[kBins] = {}, absolute[kBins] = {};
    int count[kBins] = {};
    double sq = 0.0;
    int pixels = 0;
    for (int i = 0; i < kSize * kSize; ++i) {
        if (pos[size_t(i) * 4 + 3] == 0.0f)
            continue;
        const glm::vec3 p(pos[size_t(i) * 4], pos[size_t(i) * 4 + 1], pos[size_t(i) * 4 + 2]);
        if (std::abs(p.y) > 1e-4f)
            continue; // a sphere pixel
        const double d = glm::length(p - c);
        const int bin = int((d - kHeight) / 0.25);
        if (bin < 0 || bin >= kBins)
            continue;
        const double g0 = at(without, i).g, g = at(withSphere, i).g;
        const double f = 1.0 - double(kRadius) * kRadius * kHeight / (d * d * d);
        sum[bin] += g / g0;
        absolute[bin] += g / kAlbedo;
        predicted[bin] += f;
        ++count[bin];
        sq += (g / g0 - f) * (g / g0 - f);
        ++pixels;
    }
    QVERIFY(pixels > 500);
    *worstBin = 0.0;
    for (int b = 0; b < kBins; ++b) {
        if (count[b] < 20)
            continue;
        const double measured = sum[b] / count[b], expected = predicted[b] / count[b];
        qInfo("  d in [%.2f, %.2f): %4d px, reference / unoccluded %.4f, 1 - R^2 h / d^3 %.4f, reference / albedo %.4f",
              kHeight + 0.25 * b, kHeight + 0.25 * (b + 1), count[b], measured, expected, absolute[b] / count[b]);
        *worstBin = std::max(*worstBin, std::abs(measured - expected));
    }
    qInfo("  per-pixel RMS of the ratio's error %.4f over %d ground pixels; worst bin %.4f (allowed %.3f)",
          std::sqrt(sq / pixels), pixels, *worstBin, tolerance);
    QVERIFY(*worstBin < tolerance);
}

} // namespace

class ReferenceGeometryTest : public QObject {
    Q_OBJECT
    std::unique_ptr<HeadlessContext> m_context;

private slots:
    void initTestCase() { m_context = requireContext(); }

    // (a) with the analytic sphere. At 256 spp the per-pixel error of the ratio is 0.016 RMS
    // (measured), so a bin of >= 20 pixels has a standard error <= 0.0036: the tolerance 0.015 is 4 of
    // those (measured worst bin: 0.0015 analytic, 0.0030 triangles).
    void furnaceGroundUnderTheSphere()
    {
        HeadlessRenderer h(makeConstantEnvironment(glm::vec3(1.0f)));
        const SceneDescription scene = groundScene();
        SceneDescription bare = scene;
        bare.objects.showSphere = false;
        const auto with = reference(h, scene, 256), without = reference(h, bare, 256);
        double worst = 0.0;
        checkFurnace(with, without, positions(scene), 0.015, &worst);
    }

    // (a) with the sphere as a model: the triangles go through the GPU BVH. The 64 x 32 tessellation
    // hides 0.3 % less sky than the exact sphere (well inside the tolerance).
    void furnaceGroundUnderAModel()
    {
        HeadlessRenderer h(makeConstantEnvironment(glm::vec3(1.0f)));
        h.renderer.setModel(sphereModel());
        SceneDescription scene = modelGroundScene();
        SceneDescription bare = scene;
        bare.objects.showModel = false;
        const auto with = reference(h, scene, 256), without = reference(h, bare, 256);
        double worst = 0.0;
        checkFurnace(with, without, positions(scene), 0.015, &worst);
    }

    // (a) with the model's BVH built off the UI thread (the editor's setBackgroundRays): a finely
    // tessellated sphere (512 x 256 facets, 262144 triangles) takes long enough to build that the
    // first frames see it building. Meanwhile render() draws the real-time frame and adds no samples,
    // wantsMoreFrames() is false (no frame loop while waiting), and the build's end calls the
    // listener once; then the reference traces the model as the synchronous path does (the same
    // furnace ratio within 0.015).
    void furnaceGroundUnderAModelBuiltInTheBackground()
    {
        HeadlessRenderer h(makeConstantEnvironment(glm::vec3(1.0f)));
        h.renderer.setModel(sphereMeshModel(kRadius, glm::vec3(0.0f, kHeight, 0.0f), 512, 256));
        SceneDescription scene = modelGroundScene();
        SceneDescription bare = scene;
        bare.objects.showModel = false;
        ReferenceRenderer ref(h.shaders, h.renderer);
        ReferenceSettings settings;
        settings.maxSamplesPerPixel = 256;
        ref.setSettings(settings);
        std::atomic<int> ready{0};
        ref.setBackgroundRays([&ready] { ++ready; });
        ColourTarget target(kSize, kSize);
        renderHdr(h.renderer, scene, kSize, kSize); // programs compiled: the first frame below is quick
        ref.render(scene, target.target());
        QVERIFY(ref.stats().buildingModelRays);
        QCOMPARE(ref.stats().samplesPerPixel, 0);
        QCOMPARE(ref.bvhBuilds(), 0);
        // No frame is asked for while the build runs. Its end (flag, then listener) may just have come:
        // then the listener is about to run.
        if (ref.wantsMoreFrames(scene, kSize, kSize)) {
            qInfo("the build ended before the check");
            QTRY_COMPARE_WITH_TIMEOUT(ready.load(), 1, 5000);
        }
        const std::vector<std::uint8_t> meanwhile = target.bytes();
        int lit = 0;
        for (size_t i = 0; i < meanwhile.size(); i += 4)
            lit += meanwhile[i + 1] > 0;
        QVERIFY(lit > kSize * kSize / 2); // the real-time frame was drawn meanwhile, not a black one
        QElapsedTimer clock;
        clock.start();
        while (ready.load() == 0 && clock.elapsed() < 120000)
            QThread::msleep(10);
        QCOMPARE(ready.load(), 1);
        QVERIFY(ref.wantsMoreFrames(scene, kSize, kSize));
        while (ref.wantsMoreFrames(scene, kSize, kSize))
            ref.render(scene, RenderTarget{0, kSize, kSize});
        QVERIFY(!ref.stats().buildingModelRays);
        QCOMPARE(ref.bvhBuilds(), 1);
        QCOMPARE(ref.stats().samplesPerPixel, 256);
        const auto with = ref.readReferencePixels(nullptr, nullptr), without = reference(h, bare, 256);
        double worst = 0.0;
        checkFurnace(with, without, positions(scene), 0.015, &worst);
        QCOMPARE(ready.load(), 1);
    }

    // (a) with a model that moved (issue 22, bake thread): a unit sphere mesh first 1.5 to the side,
    // then under its transform (scale R, lifted by h, turned) over the same ground, in one
    // ReferenceRenderer: the move builds no BVH (the rays enter model space through the inverse
    // transform) and the ground matches 1 - R^2 h / d^3 within the same 0.015. On the CPU, the moved
    // unit sphere and the sphere modelled in place block the same rays but for grazing ones.
    void furnaceGroundUnderAMovedModel()
    {
        HeadlessRenderer h(makeConstantEnvironment(glm::vec3(1.0f)));
        const auto unit = sphereMeshModel(1.0f, glm::vec3(0.0f));
        h.renderer.setModel(unit);
        SceneDescription scene = modelGroundScene();
        scene.objects.modelTransform.scale = glm::vec3(kRadius);
        scene.objects.modelTransform.position = glm::vec3(1.5f, kHeight, 0.3f);
        SceneDescription bare = scene;
        bare.objects.showModel = false;
        ReferenceRenderer ref(h.shaders, h.renderer);
        ReferenceSettings settings;
        settings.maxSamplesPerPixel = 256;
        ref.setSettings(settings);
        ref.render(scene, RenderTarget{0, kSize, kSize});
        QCOMPARE(ref.bvhBuilds(), 1);
        const int builtBefore = render::modelRaysBuilt();
        scene.objects.modelTransform.position = glm::vec3(0.0f, kHeight, 0.0f);
        scene.objects.modelTransform.rotationDegrees = glm::vec3(20.0f, 40.0f, 0.0f); // a sphere: no change
        while (ref.wantsMoreFrames(scene, kSize, kSize))
            ref.render(scene, RenderTarget{0, kSize, kSize});
        QCOMPARE(ref.bvhBuilds(), 1);
        QCOMPARE(render::modelRaysBuilt(), builtBefore);
        const auto with = ref.readReferencePixels(nullptr, nullptr), without = reference(h, bare, 256);
        double worst = 0.0;
        checkFurnace(with, without, positions(scene), 0.015, &worst);

        const auto placed = sphereModel();
        SceneDescription inPlace = scene;
        inPlace.objects.modelTransform = Transform{};
        const render::RayScene moved(scene, unit.get()), modelled(inPlace, placed.get());
        int differ = 0, blocked = 0;
        const int rays = 20000;
        for (int i = 0; i < rays; ++i) {
            // From ground points around the sphere, cosine-ish directions up (a fixed lattice).
            const auto lattice = [&](std::uint64_t prime) { return float((std::uint64_t(i) * prime) % rays) / float(rays); };
            const float a = 6.2831853f * float(i) / float(rays), r = 0.3f + 1.7f * lattice(7919);
            const glm::vec3 o(r * std::cos(a), 1e-3f, r * std::sin(a));
            const float u = lattice(104729), v = lattice(1299709);
            const float sr = std::sqrt(u), phi = 6.2831853f * v;
            const glm::vec3 d(sr * std::cos(phi), std::sqrt(std::max(0.0f, 1.0f - u)), sr * std::sin(phi));
            const bool x = moved.occluded(o, d, 1e30f), y = modelled.occluded(o, d, 1e30f);
            differ += x != y;
            blocked += y;
        }
        qInfo("moved unit sphere vs sphere modelled in place: %d of %d rays differ (%d blocked)", differ, rays, blocked);
        QVERIFY(blocked > 1000);
        QVERIFY(differ <= rays / 1000);
    }

    // (b) The light's segment: no Monte Carlo in it, so one sample decides. Lit pixels within 0.5 %
    // of the CPU BRDF (the half-float frame rounds to 0.05 %); shadowed pixels black.
    void pointLightShadowOnTheGround()
    {
        HeadlessRenderer h(makeConstantEnvironment(glm::vec3(0.0f)));
        SceneDescription scene = groundScene();
        scene.light.enabled = true;
        scene.light.position = glm::vec3(0.7f, 2.5f, 0.4f);
        scene.light.intensity = 10.0f;
        const auto ref = reference(h, scene, 1);
        const auto pos = positions(scene);
        const glm::vec3 c(0.0f, kHeight, 0.0f), light = scene.light.position;
        const glm::vec3 eye = cameraPosition(scene.camera);
        int shadowed = 0, lit = 0;
        double worstLit = 0.0, worstDark = 0.0;
        for (int i = 0; i < kSize * kSize; ++i) {
            const glm::vec3 p(pos[size_t(i) * 4], pos[size_t(i) * 4 + 1], pos[size_t(i) * 4 + 2]);
            if (pos[size_t(i) * 4 + 3] == 0.0f || std::abs(p.y) > 1e-4f)
                continue;
            // Closest approach of the segment p -> light to the sphere's centre.
            const glm::vec3 seg = light - p;
            const float s = std::clamp(glm::dot(c - p, seg) / glm::dot(seg, seg), 0.0f, 1.0f);
            const float miss = glm::length(p + s * seg - c) - kRadius;
            if (std::abs(miss) < 0.01f)
                continue; // at the shadow's edge the fragment's interpolated position decides
            const double value = at(ref, i).g;
            if (miss < 0.0f) {
                ++shadowed;
                worstDark = std::max(worstDark, value);
                continue;
            }
            const glm::dvec3 N(0, 1, 0), L = glm::normalize(glm::dvec3(seg)), V = glm::normalize(glm::dvec3(eye - p));
            const glm::dvec3 H = glm::normalize(L + V);
            const double NdotL = L.y, NdotV = V.y, r2 = glm::dot(glm::dvec3(seg), glm::dvec3(seg));
            const double F = brdf::fresnelSchlick(glm::dot(V, H), glm::dvec3(0.0)).x;
            const double spec = brdf::distributionGgx(glm::dot(N, H), 1.0) *
                                brdf::geometrySmith(NdotV, NdotL, brdf::smithKDirect(1.0)) / (4.0 * NdotV * NdotL);
            const double expected = ((1.0 - F) * kAlbedo / M_PI + F * spec) * NdotL * scene.light.intensity / r2;
            worstLit = std::max(worstLit, std::abs(value / expected - 1.0));
            ++lit;
        }
        qInfo("point light: %d lit ground pixels, worst relative error %.5f; %d shadowed, brightest %.6f", lit,
              worstLit, shadowed, worstDark);
        QVERIFY(lit > 500 && shadowed > 50);
        QVERIFY(worstLit < 5e-3);
        QVERIFY(worstDark < 1e-6);
    }

    // The layered lobes see the scene as the base does: with the base black (specular 0, so F0 = F90
    // = 0), a coat-only or sheen-only sphere in the furnace loses the ground's solid angle on its
    // lower half once the plane is under it, and its upper cap keeps nearly all of its light. Before
    // the lobes traced their rays, both halves kept the same light (ratio 1). The sheen's lobe is
    // wide and grazing, so even the cap sees some of the ground.
    void layeredLobesAreOccluded_data()
    {
        QTest::addColumn<bool>("coat");
        QTest::newRow("clearcoat") << true;
        QTest::newRow("sheen") << false;
    }
    void layeredLobesAreOccluded()
    {
        QFETCH(bool, coat);
        HeadlessRenderer h(makeConstantEnvironment(glm::vec3(1.0f)));
        SceneDescription scene = groundScene();
        scene.camera.pitchDegrees = 5.0f; // from the side: the sphere's lower half is in view
        scene.material.baseColor = glm::vec3(0.0f);
        scene.material.specular = 0.0f;
        if (coat) {
            scene.material.clearcoat = 1.0f;
            scene.material.clearcoatRoughness = 0.5f;
        } else {
            scene.material.sheenColor = glm::vec3(1.0f);
            scene.material.sheenRoughness = 0.5f;
        }
        SceneDescription floating = scene;
        floating.objects.showPlane = false;
        SceneDescription bare = scene;
        bare.material.clearcoat = 0.0f;
        bare.material.sheenColor = glm::vec3(0.0f);
        const auto with = reference(h, scene, 64), without = reference(h, floating, 64);
        const auto baseOnly = reference(h, bare, 16);
        const auto pos = positions(scene);
        const glm::vec3 c(0.0f, kHeight, 0.0f);
        double lower[2] = {}, upper[2] = {}, base = 0.0;
        int lowerCount = 0, upperCount = 0;
        for (int i = 0; i < kSize * kSize; ++i) {
            const glm::vec3 p(pos[size_t(i) * 4], pos[size_t(i) * 4 + 1], pos[size_t(i) * 4 + 2]);
            if (pos[size_t(i) * 4 + 3] == 0.0f || std::abs(glm::length(p - c) - kRadius) > 1e-3f)
                continue; // not a sphere pixel
            const float ny = (p.y - kHeight) / kRadius;
            base = std::max(base, double(at(baseOnly, i).g));
            if (ny < -0.3f) {
                lower[0] += at(with, i).g;
                lower[1] += at(without, i).g;
                ++lowerCount;
            } else if (ny > 0.6f) {
                upper[0] += at(with, i).g;
                upper[1] += at(without, i).g;
                ++upperCount;
            }
        }
        const double lowerRatio = lower[0] / lower[1], upperRatio = upper[0] / upper[1];
        qInfo("%s alone: lower half keeps %.3f of its light over the ground (%d px), upper cap %.3f (%d px); "
              "black base at most %.2e",
              coat ? "clearcoat" : "sheen", lowerRatio, lowerCount, upperRatio, upperCount, base);
        QVERIFY(lowerCount > 30 && upperCount > 30);
        QVERIFY(base < 1e-4);
        QVERIFY(lower[1] > 0.0 && upper[1] > 0.0);
        QVERIFY(lowerRatio < 0.8);
        QVERIFY(upperRatio > lowerRatio + 0.2);
        if (coat)
            QVERIFY(upperRatio > 0.95);
    }
};

QTEST_MAIN(ReferenceGeometryTest)
#include "test_reference_geometry.moc"
