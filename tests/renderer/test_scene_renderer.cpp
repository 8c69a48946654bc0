// The scene renderer end to end on headless EGL: pixel values of the HDR result are read back and
// compared with what the scene implies (environment faces, exposure, permutations).
#include "support/headless_renderer.h"
#include "support/test_environments.h"
#include "support/test_scenes.h"
#include "support/test_support.h"

#include <QTest>

#include <algorithm>
#include <cmath>

using namespace lookbench;
using namespace lookbench::test;

namespace {
constexpr int kSize = 96;
// RGBA16F targets hold 11 significant bits: 2^-11 relative, plus the split-sum at roughness 0.03
// (A + B = 0.99x at NdotV = 1) and linear filtering inside one face: 3 % of the face colour.
constexpr float kMirrorTolerance = 0.03f;

} // namespace

class SceneRendererTest : public QObject {
    Q_OBJECT
    std::unique_ptr<HeadlessContext> m_context;

private slots:
    void initTestCase() { m_context = requireContext(); }

    void sphereIsLitAndFinite()
    {
        HeadlessRenderer gpu(makeFaceEnvironment(sixColours()));
        SceneDescription scene = bareScene();
        scene.light.enabled = true;
        const HdrFrame f = gpu.renderHdr(scene, kSize, kSize);
        QCOMPARE(f.width, kSize);
        QCOMPARE(f.height, kSize);
        QVERIFY(f.allFinite());
        const glm::vec3 c = f.centre();
        QVERIFY2(luminance(c) > 0.05f, str(c));
        // The sphere is not the sky: the sky straight ahead is the -Z face (yellow), the sphere's
        // grey dielectric is lit mostly by the +Z face and the light.
        QVERIFY2(!nearScaled(c, sixColours()[5], 0.05f), str(c));
        QVERIFY(gpu.renderer.lastFrame().shaderKey.find("USE_PUNCTUAL_LIGHT") != std::string::npos);
        QVERIFY(gpu.renderer.lastFrame().shaderKey.find("USE_IBL") != std::string::npos);
        QVERIFY(gpu.renderer.lastFrame().drawCalls >= 3); // sphere, gizmo, sky
        QVERIFY(gpu.renderer.takeTextureErrors().empty());
    }

    void lowerRoughnessGivesSharperHighlight()
    {
        HeadlessRenderer gpu;
        SceneDescription scene = bareScene();
        scene.light.enabled = true;
        scene.light.position = glm::vec3(0.0f, 0.0f, 6.0f); // behind the camera: highlight at the centre
        scene.material.baseColor = glm::vec3(0.2f);
        const auto measure = [&](float roughness, float* peak) {
            scene.material.roughness = roughness;
            const HdrFrame f = gpu.renderHdr(scene, kSize, kSize);
            float p = 0.0f;
            for (int y = 0; y < f.height; ++y)
                for (int x = 0; x < f.width; ++x)
                    p = std::max(p, luminance(f.at(x, y)));
            int bright = 0;
            for (int y = 0; y < f.height; ++y)
                for (int x = 0; x < f.width; ++x)
                    bright += luminance(f.at(x, y)) > 0.5f * p;
            *peak = p;
            return bright;
        };
        float sharpPeak = 0.0f, broadPeak = 0.0f;
        const int sharpArea = measure(0.15f, &sharpPeak);
        const int broadArea = measure(0.6f, &broadPeak);
        QVERIFY2(sharpPeak > 2.0f * broadPeak, qPrintable(QString("peaks %1 vs %2").arg(sharpPeak).arg(broadPeak)));
        QVERIFY2(sharpArea < broadArea, qPrintable(QString("areas %1 vs %2").arg(sharpArea).arg(broadArea)));
        QVERIFY(sharpArea > 0);
    }

    void environmentRotationMovesTheReflection()
    {
        const FaceColours faces = sixColours();
        HeadlessRenderer gpu(makeFaceEnvironment(faces));
        SceneDescription scene = bareScene();
        scene.material.baseColor = glm::vec3(1.0f);
        scene.material.metallic = 1.0f;
        scene.material.roughness = 0.0f;
        // Head on, the mirror's centre reflects +Z.
        HdrFrame f = gpu.renderHdr(scene, kSize, kSize);
        QVERIFY2(nearScaled(f.centre(), faces[4], kMirrorTolerance), str(f.centre()));
        // The environment turned +90 degrees about +Y brings its -X face to +Z.
        scene.environment.rotationDegrees = 90.0f;
        f = gpu.renderHdr(scene, kSize, kSize);
        QVERIFY2(nearScaled(f.centre(), faces[1], kMirrorTolerance), str(f.centre()));
        // The sky turns with it: straight ahead (-Z) now shows the environment's +X face.
        scene.objects.showSphere = false;
        f = gpu.renderHdr(scene, kSize, kSize);
        QVERIFY2(nearScaled(f.centre(), faces[0], 2e-3f), str(f.centre()));
        scene.environment.rotationDegrees = 0.0f;
        f = gpu.renderHdr(scene, kSize, kSize);
        QVERIFY2(nearScaled(f.centre(), faces[5], 2e-3f), str(f.centre()));
    }

    void backgroundModesDiffer()
    {
        const FaceColours faces = sixColours();
        HeadlessRenderer gpu(makeFaceEnvironment(faces));
        SceneDescription scene = bareScene();
        scene.objects.showSphere = false;
        scene.environment.background = BackgroundMode::Environment;
        const glm::vec3 sharp = gpu.renderHdr(scene, kSize, kSize).centre();
        scene.environment.background = BackgroundMode::BlurredEnvironment;
        scene.environment.backgroundBlurRoughness = 0.5f; // LOD 2 of 5: half way to the average
        const glm::vec3 blurred = gpu.renderHdr(scene, kSize, kSize).centre();
        scene.environment.background = BackgroundMode::SolidColor;
        scene.environment.backgroundColor = glm::vec3(0.25f, 0.5f, 0.75f);
        const HdrFrame solid = gpu.renderHdr(scene, kSize, kSize);
        // 2e-3: half-float storage of values below 1 (2^-11 relative) with room for one rounding.
        QVERIFY2(nearScaled(sharp, faces[5], 2e-3f), str(sharp));
        QVERIFY2(nearScaled(blurred, glm::mix(faces[5], averageColour(faces), 0.5f), 2e-3f), str(blurred));
        QVERIFY2(nearScaled(solid.centre(), scene.environment.backgroundColor, 2e-3f), str(solid.centre()));
        QVERIFY2(nearScaled(solid.at(0, 0), scene.environment.backgroundColor, 2e-3f), str(solid.at(0, 0)));
        QVERIFY(glm::length(sharp - blurred) > 0.1f);
    }

    void exposureAndIntensityScaleSkyAndShadingAlike()
    {
        HeadlessRenderer gpu(makeFaceEnvironment(sixColours()));
        SceneDescription scene = bareScene();
        scene.material.roughness = 0.4f;
        const HdrFrame base = gpu.renderHdr(scene, kSize, kSize);
        scene.environment.exposureEV = 1.0f;
        scene.environment.intensity = 1.5f; // 2^1 * 1.5 = 3x
        const HdrFrame brighter = gpu.renderHdr(scene, kSize, kSize);
        // The sphere (diffuse + specular) and the sky (corner) scale by the same factor.
        for (const auto& [x, y] : {std::pair{kSize / 2, kSize / 2}, std::pair{2, 2}, std::pair{kSize / 2, kSize / 3}}) {
            const glm::vec3 a = base.at(x, y) * 3.0f, b = brighter.at(x, y);
            QVERIFY2(nearScaled(b, a, 3e-3f), str(a) + " vs " + str(b));
        }
    }

    void slidersNeverRecompile()
    {
        HeadlessRenderer gpu(makeFaceEnvironment(sixColours()));
        SceneDescription scene = bareScene();
        scene.light.enabled = true;
        gpu.renderHdr(scene, 32, 32);
        const size_t programs = gpu.shaders.compiledProgramCount();
        scene.material.roughness = 0.9f;
        scene.material.metallic = 0.7f;
        scene.material.baseColor = glm::vec3(0.3f, 0.6f, 0.1f);
        scene.material.emissiveColor = glm::vec3(0.5f);
        scene.environment.rotationDegrees = 33.0f;
        scene.environment.exposureEV = -1.0f;
        scene.light.position = glm::vec3(-2.0f, 1.0f, 3.0f);
        scene.light.intensity = 5.0f;
        scene.objects.sphereTransform.rotationDegrees = glm::vec3(10.0f, 20.0f, 30.0f);
        scene.camera.yawDegrees = 45.0f;
        gpu.renderHdr(scene, 32, 32);
        QCOMPARE(gpu.renderer.lastFrame().programsCompiledThisFrame, 0);
        QCOMPARE(gpu.shaders.compiledProgramCount(), programs);
        // No maps: no tangent-frame work and no parallax in any program.
        QVERIFY(!gpu.shaders.anyProgramDefines("HAS_VERTEX_TANGENTS"));
        QVERIFY(!gpu.shaders.anyProgramDefines("HAS_HEIGHT_MAP"));
        QVERIFY(!gpu.shaders.anyProgramDefines("MATERIAL_TRANSMISSION"));
    }

    void lightOffCompilesNoPunctualCode()
    {
        HeadlessRenderer gpu(makeFaceEnvironment(sixColours()));
        gpu.renderHdr(bareScene(), 32, 32);
        QVERIFY(!gpu.shaders.anyProgramDefines("USE_PUNCTUAL_LIGHT"));
        QCOMPARE(gpu.renderer.lastFrame().drawCalls, 2); // sphere and sky, no gizmo
    }

    void transmissionRefractsTheEnvironment()
    {
        const FaceColours faces = sixColours();
        HeadlessRenderer gpu(makeFaceEnvironment(faces));
        SceneDescription scene = bareScene();
        scene.material.baseColor = glm::vec3(1.0f);
        scene.material.roughness = 0.0f;
        const glm::vec3 opaque = gpu.renderHdr(scene, kSize, kSize).centre();
        scene.material.transmission = 1.0f;
        const glm::vec3 clear = gpu.renderHdr(scene, kSize, kSize).centre();
        QVERIFY(gpu.shaders.anyProgramDefines("MATERIAL_TRANSMISSION"));
        // Head on, the refracted ray goes straight through to -Z (yellow, little blue); the opaque
        // white dielectric shows the diffuse irradiance of the +Z face (blue).
        QVERIFY2(clear.b < 0.3f && clear.r > 0.8f && clear.g > 0.8f, str(clear));
        QVERIFY2(opaque.b > opaque.r, str(opaque));
    }

    void frameEndsWithTheDisplayPass()
    {
        // Solid background 0.25, linear tonemapper, sRGB encoding: the target holds the sRGB code
        // value of 0.25 (0.5371), read back from an RGBA32F target (no 8-bit rounding in the way).
        HeadlessRenderer gpu;
        SceneDescription scene = bareScene();
        scene.objects.showSphere = false;
        scene.environment.background = BackgroundMode::SolidColor;
        scene.environment.backgroundColor = glm::vec3(0.25f);
        scene.display.tonemapper = Tonemapper::Linear;
        scene.display.encoding = DisplayEncoding::Srgb;
        const ColourTarget target(16, 16, GL_RGBA32F);
        gpu.renderer.render(scene, target.target());
        const std::vector<glm::vec4> px = target.texels();
        const float expected = 1.055f * std::pow(0.25f, 1.0f / 2.4f) - 0.055f;
        QVERIFY2(std::abs(px[0].r - expected) < 1e-3f && std::abs(px[8 * 16 + 8].g - expected) < 1e-3f,
                 qPrintable(QString::number(px[0].r)));
        QVERIFY(gpu.renderer.takeTextureErrors().empty());
    }

    void msaaSmoothsTheSilhouette()
    {
        HeadlessRenderer gpu;
        SceneDescription scene = bareScene();
        scene.environment.background = BackgroundMode::SolidColor;
        scene.environment.backgroundColor = glm::vec3(0.0f);
        scene.material.emissiveColor = glm::vec3(1.0f);
        const auto partial = [&](int samples) {
            scene.options.msaaSamples = samples;
            const HdrFrame f = gpu.renderHdr(scene, 64, 64);
            int n = 0;
            for (float v : f.rgb)
                n += v > 0.02f && v < 0.98f;
            return n;
        };
        // Emissive 1 on black: without MSAA every pixel is 0 or 1; with it the edge has coverage steps.
        QCOMPARE(partial(1), 0);
        QVERIFY(partial(4) > 30);
    }
};

QTEST_GUILESS_MAIN(SceneRendererTest)
#include "test_scene_renderer.moc"
