// Shadow catcher (issue 22, USE_SHADOW_CATCHER): the ground shows only its shadows over the background.
// Pixels read back, ground pixels found by the RayScene's position AOV:
//  - the CPU twin (math/shadow_catcher.h) on plain values;
//  - one point light, black environment, solid background: every lit ground pixel of the catcher frame
//    is the background times shadowed / unshadowed luminance of the ordinary frames (shadows on / off);
//    far from the sphere it is the background, in the umbra black; the sphere is drawn as without it;
//  - white furnace with contact occlusion and the environment as background: the catcher ground is
//    1 - R^2 h / d^3 (the sky the sphere hides), and with 4 samples (sky in the resolve) far pixels are
//    the sky;
//  - a transparent export: alpha 0 far away, the shadow's opacity in the umbra, black colour;
//  - the key: the bit only where the catcher is drawn, never in the reference.
#include "math/shadow_catcher.h"
#include "render/aov_image.h"
#include "render/ray_scene.h"
#include "render/reference_renderer.h"
#include "render/tiled_export.h"
#include "scene/look_file.h"
#include "support/headless_renderer.h"
#include "support/test_environments.h"
#include "support/test_scenes.h"
#include "support/test_support.h"

#include <QTest>

#include <cmath>
#include <cstring>

using namespace lookbench;
using namespace lookbench::test;

namespace {
constexpr int kSize = 96;
constexpr float kRadius = 0.5f, kHeight = 0.8f;
const glm::vec3 kCentre(0.0f, kHeight, 0.0f);
const glm::vec3 kLight(0.7f, 2.5f, 0.4f);
const glm::vec3 kBackground(0.3f, 0.5f, 0.7f);

SceneDescription lightScene(bool catcher)
{
    SceneDescription s = sphereOnGround(kRadius, kHeight);
    s.light.enabled = true;
    s.light.position = kLight;
    s.light.intensity = 10.0f;
    s.light.castsShadows = true;
    s.light.size = 0.05f;
    s.environment.background = BackgroundMode::SolidColor;
    s.environment.backgroundColor = kBackground;
    s.objects.shadowCatcher = catcher;
    return s;
}

struct ScenePixel {
    int x = 0, y = 0;
    glm::vec3 p{0.0f};
    bool covered = false, ground = false;
};

std::vector<ScenePixel> scenePixels(const SceneDescription& scene, int w, int h)
{
    const auto pos = render::renderAov(scene, render::RayScene(scene, nullptr), render::AovKind::Position, w, h);
    std::vector<ScenePixel> out;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const size_t i = (size_t(y) * size_t(w) + size_t(x)) * 4;
            ScenePixel px;
            px.x = x;
            px.y = y;
            px.p = glm::vec3(pos[i], pos[i + 1], pos[i + 2]);
            px.covered = pos[i + 3] > 0.0f;
            px.ground = px.covered && std::abs(px.p.y) < 1e-4f;
            out.push_back(px);
        }
    return out;
}

// How far the segment from p to the light passes outside the sphere (negative: it crosses it).
float segmentMiss(const glm::vec3& p)
{
    const glm::vec3 seg = kLight - p;
    const float s = std::clamp(glm::dot(kCentre - p, seg) / glm::dot(seg, seg), 0.0f, 1.0f);
    return glm::length(p + s * seg - kCentre) - kRadius;
}

float maxAbs(const glm::vec3& v)
{
    return std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
}

std::vector<std::uint8_t> exportPixels(SceneRenderer& renderer, const SceneDescription& scene,
                                       const render::ExportSettings& settings)
{
    render::TiledExport image(renderer, scene, settings);
    while (image.renderNextTile()) {
    }
    if (!image.error().empty())
        qFatal("export failed: %s", image.error().c_str());
    return image.pixels();
}
} // namespace

class ShadowCatcherTest : public QObject {
    Q_OBJECT
    std::unique_ptr<HeadlessContext> m_context;

private slots:
    void initTestCase() { m_context = requireContext(); }

    void cpuTwin()
    {
        using math::shadowCatcherOpacity;
        QCOMPARE(shadowCatcherOpacity(glm::dvec3(0.25), glm::dvec3(1.0)), 0.75);
        QCOMPARE(shadowCatcherOpacity(glm::dvec3(2.0), glm::dvec3(2.0)), 0.0);
        QCOMPARE(shadowCatcherOpacity(glm::dvec3(0.0), glm::dvec3(3.0)), 1.0);
        QCOMPARE(shadowCatcherOpacity(glm::dvec3(0.0), glm::dvec3(0.0)), 0.0);  // no light: no shadow
        QCOMPARE(shadowCatcherOpacity(glm::dvec3(2.0), glm::dvec3(1.0)), 0.0);  // never brighter than the background
        QCOMPARE(shadowCatcherOpacity(glm::dvec3(-1.0), glm::dvec3(1.0)), 1.0); // never darker than black
        QVERIFY(std::isfinite(shadowCatcherOpacity(glm::dvec3(1e30), glm::dvec3(1e-30))));
        QCOMPARE(shadowCatcherOpacity(glm::dvec3(0.5), glm::dvec3(std::nan(""))), 0.0);
        // Luminance, not per channel: a red shadow on a white light is its luminance share.
        QVERIFY(std::abs(shadowCatcherOpacity(glm::dvec3(1, 0, 0), glm::dvec3(1)) - (1.0 - 0.2126)) < 1e-12);
        const glm::dvec3 over = math::shadowCatcherOver(glm::dvec3(0.2, 0.4, 0.8), 0.25);
        QVERIFY(glm::length(over - glm::dvec3(0.15, 0.3, 0.6)) < 1e-12);
    }

    // Catcher pixel = background x shadowed / unshadowed (luminance of the ordinary frames with
    // shadows on and off), within 3e-3 (half floats: the ordinary frames are read back at 11 bits).
    void pointShadowDarkensTheBackgroundByTheShadowRatio()
    {
        HeadlessRenderer h(makeConstantEnvironment(glm::vec3(0.0f)));
        SceneDescription unshadowedScene = lightScene(false);
        unshadowedScene.light.castsShadows = false;
        const HdrFrame catcher = h.renderHdr(lightScene(true), kSize, kSize);
        const HdrFrame shadowed = h.renderHdr(lightScene(false), kSize, kSize);
        const HdrFrame unshadowed = h.renderHdr(unshadowedScene, kSize, kSize);
        QVERIFY(catcher.allFinite());
        int ground = 0, far = 0, umbra = 0, sphere = 0;
        float worst = 0.0f, worstFar = 0.0f, worstUmbra = 0.0f, worstSphere = 0.0f;
        for (const ScenePixel& px : scenePixels(lightScene(true), kSize, kSize)) {
            const glm::vec3 c = catcher.at(px.x, px.y);
            if (!px.covered) { // the background itself
                QVERIFY(maxAbs(c - kBackground) < 1e-3f);
                continue;
            }
            if (!px.ground) { // the sphere, drawn as without the catcher
                worstSphere = std::max(worstSphere, maxAbs(c - shadowed.at(px.x, px.y)));
                ++sphere;
                continue;
            }
            const float lit = luminance(unshadowed.at(px.x, px.y));
            if (lit < 1e-3f)
                continue; // facing away from the light: no ratio to take
            const float ratio = std::clamp(luminance(shadowed.at(px.x, px.y)) / lit, 0.0f, 1.0f);
            worst = std::max(worst, maxAbs(c - kBackground * ratio));
            ++ground;
            const float miss = segmentMiss(px.p);
            if (miss > 0.3f) { // far outside the shadow and its penumbra
                worstFar = std::max(worstFar, maxAbs(c - kBackground));
                ++far;
            } else if (miss < -0.1f) {
                worstUmbra = std::max(worstUmbra, maxAbs(c));
                ++umbra;
            }
        }
        qInfo("catcher vs background x shadow ratio: worst %.5f over %d ground pixels; far %.5f (%d px), umbra %.5f "
              "(%d px); sphere vs ordinary frame %.5f (%d px)",
              worst, ground, worstFar, far, worstUmbra, umbra, worstSphere, sphere);
        QVERIFY(ground > 3000);
        QVERIFY(far > 2000);
        QVERIFY(umbra > 200);
        QVERIFY(worst < 3e-3f);
        QVERIFY(worstFar < 1e-3f);
        QVERIFY(worstUmbra < 1e-3f);
        QVERIFY(worstSphere < 1e-3f);
    }

    // White furnace, no light, contact occlusion on, the environment (radiance 1) as background: the
    // ground shows 1 - R^2 h / d^3 of the sky (within 3e-3, the contact term's own 2e-3 plus the
    // catcher's rounding); with 4 samples the sky comes from the resolve: there too beyond d = 2.
    void contactOcclusionDarkensTheSkyAsTheFormulaSays()
    {
        HeadlessRenderer h(makeConstantEnvironment(glm::vec3(1.0f)));
        SceneDescription s = sphereOnGround(kRadius, kHeight);
        s.options.contactOcclusion = true;
        s.options.multiScatter = false;
        s.material.ior = 1.0f;
        s.objects.shadowCatcher = true;
        const auto pixels = scenePixels(s, kSize, kSize);
        const HdrFrame one = h.renderHdr(s, kSize, kSize);
        s.options.msaaSamples = 4;
        const HdrFrame four = h.renderHdr(s, kSize, kSize);
        double worst = 0.0, worstFar4 = 0.0;
        int ground = 0, far = 0;
        for (const ScenePixel& px : pixels) {
            if (!px.ground)
                continue;
            const double d = glm::length(glm::dvec3(px.p) - glm::dvec3(kCentre));
            const double expected = 1.0 - double(kRadius * kRadius * kHeight) / (d * d * d);
            worst = std::max(worst, double(maxAbs(one.at(px.x, px.y) - glm::vec3(float(expected)))));
            ++ground;
            if (d > 2.0) { // where the formula changes little within a pixel (the samples are off-centre)
                worstFar4 = std::max(worstFar4, double(maxAbs(four.at(px.x, px.y) - glm::vec3(float(expected)))));
                ++far;
            }
        }
        qInfo("furnace catcher vs 1 - R^2 h / d^3: worst %.5f over %d ground pixels; 4 samples, d > 2: %.5f (%d px)",
              worst, ground, worstFar4, far);
        QVERIFY(ground > 3000);
        QVERIFY(far > 300);
        QVERIFY(worst < 3e-3);
        QVERIFY(worstFar4 < 3e-3);
    }

    // --transparent: alpha is the shadow's opacity with black colour; 0 far from the sphere, full in
    // its umbra; the sphere itself is opaque.
    void transparentExportKeepsOnlyTheShadowsAlpha()
    {
        HeadlessRenderer h(makeConstantEnvironment(glm::vec3(0.0f)));
        const SceneDescription scene = lightScene(true);
        const auto rgba = exportPixels(h.renderer, scene, {kSize, kSize, 1, true, 1024});
        int far = 0, umbra = 0, sphere = 0, penumbra = 0;
        for (const ScenePixel& px : scenePixels(scene, kSize, kSize)) {
            const size_t i = (size_t(px.y) * kSize + size_t(px.x)) * 4;
            const int alpha = rgba[i + 3], rgb = rgba[i] + rgba[i + 1] + rgba[i + 2];
            if (!px.covered) {
                QCOMPARE(alpha, 0);
                continue;
            }
            if (!px.ground) {
                QCOMPARE(alpha, 255);
                ++sphere;
                continue;
            }
            const float miss = segmentMiss(px.p);
            if (miss > 0.3f) {
                QCOMPARE(alpha, 0);
                ++far;
            } else if (miss < -0.1f) {
                QVERIFY2(alpha >= 254, qPrintable(QString("umbra alpha %1").arg(alpha)));
                QCOMPARE(rgb, 0);
                ++umbra;
            } else if (alpha > 0 && alpha < 255) {
                QCOMPARE(rgb, 0); // a partial shadow is black too
                ++penumbra;
            }
        }
        qInfo("transparent catcher: %d far ground pixels alpha 0, %d umbra pixels opaque black, %d partial, %d sphere",
              far, umbra, penumbra, sphere);
        QVERIFY(far > 2000);
        QVERIFY(umbra > 200);
        QVERIFY(sphere > 500);
    }

    // The bit is in the plane's key only with the catcher on (the sphere hidden, the key shown is the
    // plane's); the reference draws the ground itself and restarts nothing when it is toggled.
    void keyAndReference()
    {
        HeadlessRenderer h(makeConstantEnvironment(glm::vec3(1.0f)));
        h.renderer.setDirectDisplay(false);
        SceneDescription s = sphereOnGround(kRadius, kHeight);
        s.objects.showSphere = false;
        h.renderHdr(s, 32, 32);
        QVERIFY(!QString::fromStdString(h.renderer.lastFrame().shaderKey).contains("USE_SHADOW_CATCHER"));
        s.objects.shadowCatcher = true;
        h.renderHdr(s, 32, 32);
        QVERIFY(QString::fromStdString(h.renderer.lastFrame().shaderKey).contains("USE_SHADOW_CATCHER"));
        s.objects.showPlane = false; // the catcher is the plane's
        h.renderHdr(s, 32, 32);
        QVERIFY(!QString::fromStdString(h.renderer.lastFrame().shaderKey).contains("USE_SHADOW_CATCHER"));

        s.objects.showPlane = true;
        ReferenceRenderer ref(h.shaders, h.renderer);
        ReferenceSettings settings;
        settings.maxSamplesPerPixel = 8;
        ref.setSettings(settings);
        ref.render(s, RenderTarget{0, 32, 32});
        QVERIFY(!ref.wantsMoreFrames(s, 32, 32)); // converged, and the catcher does not restart it
        SceneDescription ground = s;
        ground.objects.shadowCatcher = false;
        QVERIFY(!ref.wantsMoreFrames(ground, 32, 32));
        // The reference's ground is the lit ground (albedo 0.5 in a white furnace), not the sky.
        const auto mean = ref.readReferencePixels(nullptr, nullptr);
        const size_t centre = (size_t(24) * 32 + 16) * 3 + 1; // a ground pixel below the centre
        QVERIFY2(mean[centre] > 0.3f && mean[centre] < 0.7f, qPrintable(QString::number(mean[centre])));
    }

    // A look keeps it (objects.shadowCatcher), and a look without the key leaves it off.
    void savedInTheLook()
    {
        LookDocument doc;
        doc.scene.objects.showPlane = true;
        doc.scene.objects.shadowCatcher = true;
        std::string error;
        const auto back = parseLook(lookToJson(doc, "/tmp"), "/tmp/a.lookbench", &error);
        QVERIFY2(back, error.c_str());
        QVERIFY(back->scene.objects.shadowCatcher);
        doc.scene.objects.shadowCatcher = false;
        QVERIFY(!parseLook(lookToJson(doc, "/tmp"), "/tmp/a.lookbench", &error)->scene.objects.shadowCatcher);
        doc.scene.objects.shadowCatcher = true;
        std::string text = lookToJson(doc, "/tmp");
        const size_t at = text.find("\"shadowCatcher\": true");
        QVERIFY(at != std::string::npos);
        text.replace(at, std::strlen("\"shadowCatcher\": true"), "\"shadowCatcher\": 3");
        const auto bad = parseLook(text, "/tmp/b.lookbench", &error);
        QVERIFY(!bad);
        QVERIFY2(QString::fromStdString(error).contains("shadowCatcher"), error.c_str());
    }
};

QTEST_MAIN(ShadowCatcherTest)
#include "test_shadow_catcher.moc"
