// Multisampled frames do not rasterise the sky into their samples: the resolve composites it behind
// them (shaders/scene/sky_resolve.frag.glsl). 1-sample frames still draw the skybox, so the two
// can be compared: the same sky in every background mode, and surfaces, opaque or blended,
// composited over it as drawing the sky first would have. Both kinds of frame touch only the
// pixels their draws can cover (coverage bounds), which changes no pixel.
#include "math/cube_map.h"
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
constexpr int kWidth = 96, kHeight = 64;
// Both frames store half floats (2^-11 relative rounding); the two sky directions of a pixel (the
// skybox's interpolated one, the resolve's unprojected one) differ by float rounding, which moves a
// bilinear lookup by far less than that. 2^-9 relative allows both roundings with room.
constexpr float kRelativeTolerance = 1.0f / 512.0f;
constexpr float kAbsoluteTolerance = 1e-5f;

bool close(const glm::vec3& a, const glm::vec3& b)
{
    for (int c = 0; c < 3; ++c)
        if (std::abs(a[c] - b[c]) > kRelativeTolerance * std::max(std::abs(a[c]), std::abs(b[c])) + kAbsoluteTolerance)
            return false;
    return true;
}

// A pixel next to a jump in `f` (a silhouette, a cube face's edge): there 4 samples per pixel see
// more than the pixel centre does. Everywhere else all samples take the centre's value, since the
// fragment shader runs once per pixel, so the two frames must agree to rounding. Smooth shading
// changes by far less than 5 % from one pixel to the next.
bool nearJump(const HdrFrame& f, int x, int y)
{
    const glm::vec3 c = f.at(x, y);
    for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
            const glm::vec3 d = glm::abs(f.at(x + dx, y + dy) - c);
            if (std::max({d.r, d.g, d.b}) > 0.05f * std::max({c.r, c.g, c.b}) + 1e-3f)
                return true;
        }
    return false;
}

constexpr int kInteriorPixels = (kWidth - 2) * (kHeight - 2);

struct FrameComparison {
    int compared = 0;  // interior pixels away from jumps in the 1-sample frame
    int differing = 0; // of those, pixels where the multisampled frame differs
    QByteArray firstDifference;
};

FrameComparison compareAwayFromJumps(const HdrFrame& oneSample, const HdrFrame& multisampled)
{
    FrameComparison c;
    for (int y = 1; y + 1 < oneSample.height; ++y)
        for (int x = 1; x + 1 < oneSample.width; ++x) {
            if (nearJump(oneSample, x, y))
                continue;
            ++c.compared;
            const glm::vec3 a = oneSample.at(x, y), b = multisampled.at(x, y);
            if (!close(a, b) && c.differing++ == 0)
                c.firstDifference = "pixel (" + QByteArray::number(x) + ", " + QByteArray::number(y) + "): 1 sample (" +
                                    QByteArray::number(a.r) + ", " + QByteArray::number(a.g) + ", " +
                                    QByteArray::number(a.b) + "), 4 samples (" + QByteArray::number(b.r) + ", " +
                                    QByteArray::number(b.g) + ", " + QByteArray::number(b.b) + ")";
        }
    return c;
}

// An oblique view of a rotated six-colour environment: three faces and their edges on screen.
SceneDescription skyScene()
{
    SceneDescription s = bareScene();
    s.objects.showSphere = false;
    s.camera.yawDegrees = 35.0f;
    s.camera.pitchDegrees = 25.0f;
    s.environment.rotationDegrees = 20.0f;
    s.environment.intensity = 2.0f;
    return s;
}

HdrFrame renderWithSamples(SceneRenderer& renderer, SceneDescription scene, int samples)
{
    scene.options.msaaSamples = samples;
    return renderHdr(renderer, scene, kWidth, kHeight);
}

// An environment that changes smoothly across every face edge and corner (each texel holds its
// direction, mapped into [0, 1]), in big texels: a border texel taken from the wrong neighbour,
// or a corner filtered differently, shows as a step the seamless cube lookup does not have.
std::shared_ptr<EnvironmentMaps> makeSmoothEnvironment(int size)
{
    auto env = makeFaceEnvironment(sixColours());
    env->environment = gl::createTexture(GL_TEXTURE_CUBE_MAP);
    glTextureStorage2D(env->environment.id(), 1, GL_RGBA32F, size, size);
    std::vector<float> texels(size_t(size) * size * 4);
    for (int face = 0; face < 6; ++face) {
        for (int y = 0; y < size; ++y)
            for (int x = 0; x < size; ++x) {
                const glm::vec3 d = glm::normalize(glm::vec3(cubeTexelDirection(face, x, y, size)));
                const size_t i = (size_t(y) * size + x) * 4;
                texels[i] = 0.5f + 0.5f * d.x;
                texels[i + 1] = 0.5f + 0.5f * d.y;
                texels[i + 2] = 0.5f + 0.5f * d.z;
                texels[i + 3] = 1.0f;
            }
        glTextureSubImage3D(env->environment.id(), 0, 0, 0, face, size, size, 1, GL_RGBA, GL_FLOAT, texels.data());
    }
    glTextureParameteri(env->environment.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTextureParameteri(env->environment.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    env->environmentSize = size;
    return env;
}

DisplayFrame renderFrame(SceneRenderer& renderer, SceneDescription scene, int samples)
{
    scene.options.msaaSamples = samples;
    return renderDisplay(renderer, scene, kWidth, kHeight);
}
} // namespace

class MultisampleSkyTest : public QObject {
    Q_OBJECT
    std::unique_ptr<HeadlessContext> m_context;
    std::shared_ptr<EnvironmentMaps> m_environment;

    void verifySameAtOneAndFourSamples(SceneRenderer& renderer, const SceneDescription& scene, double minComparedFraction,
                                       const QByteArray& what)
    {
        const HdrFrame one = renderWithSamples(renderer, scene, 1);
        const HdrFrame four = renderWithSamples(renderer, scene, 4);
        QVERIFY2(one.allFinite() && four.allFinite(), what);
        const FrameComparison c = compareAwayFromJumps(one, four);
        const QByteArray detail = what + ": " + QByteArray::number(c.compared) + " pixels compared, " +
                                  QByteArray::number(c.differing) + " differ; " + c.firstDifference;
        qInfo("%s", detail.constData());
        QVERIFY2(c.compared >= minComparedFraction * kInteriorPixels, detail);
        QCOMPARE(c.differing, 0);
    }

private slots:
    void initTestCase()
    {
        m_context = requireContext();
        m_environment = makeFaceEnvironment(sixColours());
    }

    void theResolvedSkyIsTheSkyboxForEveryBackground()
    {
        HeadlessRenderer gpu(m_environment);
        for (BackgroundMode mode :
             {BackgroundMode::Environment, BackgroundMode::BlurredEnvironment, BackgroundMode::SolidColor}) {
            SceneDescription scene = skyScene();
            scene.environment.background = mode;
            scene.environment.backgroundColor = glm::vec3(0.2f, 0.4f, 0.8f);
            // Face edges are not flat: most of the frame still is.
            verifySameAtOneAndFourSamples(gpu.renderer, scene, 0.8, "background " + QByteArray::number(int(mode)));
        }
        // The sharp sky shows three distinct faces, so a wrong direction could not pass.
        const HdrFrame four = renderWithSamples(gpu.renderer, skyScene(), 4);
        std::vector<glm::vec3> colours;
        for (int y = 0; y < kHeight; y += 4)
            for (int x = 0; x < kWidth; x += 4)
                if (std::none_of(colours.begin(), colours.end(), [&](const glm::vec3& c) { return close(c, four.at(x, y)); }))
                    colours.push_back(four.at(x, y));
        QVERIFY2(colours.size() >= 3, QByteArray::number(int(colours.size())));
        // No environment: black, as the skybox shows.
        gpu.renderer.setEnvironment(nullptr);
        verifySameAtOneAndFourSamples(gpu.renderer, skyScene(), 0.99, "no environment");
        QCOMPARE(renderWithSamples(gpu.renderer, skyScene(), 4).centre(), glm::vec3(0.0f));
    }

    void surfacesCompositeOverTheResolvedSky()
    {
        HeadlessRenderer gpu(m_environment);
        // Opaque: the preview sphere in front of the sky.
        SceneDescription opaque = bareScene();
        opaque.environment.intensity = 2.0f;
        verifySameAtOneAndFourSamples(gpu.renderer, opaque, 0.6, "opaque sphere");
        // Blended: a half-transparent emissive quad over the sky, which shows through it.
        SceneDescription blended = opaque;
        blended.objects.showSphere = false;
        blended.objects.showModel = true;
        gpu.renderer.setModel(quadModel(AlphaMode::Blend, 0.5f, false));
        verifySameAtOneAndFourSamples(gpu.renderer, blended, 0.6, "blended quad");
        SceneDescription skyOnly = blended;
        skyOnly.objects.showModel = false;
        const glm::vec3 quad = renderWithSamples(gpu.renderer, blended, 4).centre();
        const glm::vec3 sky = renderWithSamples(gpu.renderer, skyOnly, 4).centre();
        // The quad is on screen (the comparison above covered it, not just sky).
        QVERIFY2(!close(quad, sky), QByteArray::number(quad.r) + " " + QByteArray::number(sky.r));
    }

    void theSkyboxFacesAreTheSeamlessCube()
    {
        // 1-sample frames draw the environment's sky from its bordered 2D faces
        // (scene/sky_faces.comp.glsl), the resolve still looks the cube up: across face edges and
        // at a corner of a smooth, coarse (8 x 8 texel) environment the two agree everywhere.
        HeadlessRenderer gpu(makeSmoothEnvironment(8));
        for (const auto& [yaw, pitch] : {std::pair{35.0f, 25.0f}, std::pair{45.0f, 35.26f}, std::pair{-100.0f, -50.0f}}) {
            SceneDescription scene = skyScene();
            scene.camera.yawDegrees = yaw;
            scene.camera.pitchDegrees = pitch;
            scene.camera.fovYDegrees = 90.0f; // three faces, their edges and the corner where they meet
            const HdrFrame one = renderWithSamples(gpu.renderer, scene, 1);
            const HdrFrame four = renderWithSamples(gpu.renderer, scene, 4);
            int differing = 0;
            QByteArray first;
            for (int y = 0; y < kHeight; ++y)
                for (int x = 0; x < kWidth; ++x)
                    if (!close(one.at(x, y), four.at(x, y)) && differing++ == 0)
                        first = QByteArray::number(x) + ", " + QByteArray::number(y) + ": " +
                                QByteArray::number(one.at(x, y).r) + " / " + QByteArray::number(four.at(x, y).r);
            QVERIFY2(differing == 0, QByteArray::number(differing) + " pixels differ, first " + first);
        }
    }

    void switchingTheBackgroundCompilesNothing()
    {
        // The first frame builds every background mode's programs (the 1-sample skybox's from the
        // environment's faces among them); switching the mode afterwards compiles nothing.
        for (int samples : {1, 4}) {
            HeadlessRenderer gpu(m_environment);
            SceneDescription scene = skyScene();
            renderWithSamples(gpu.renderer, scene, samples);
            for (BackgroundMode mode :
                 {BackgroundMode::BlurredEnvironment, BackgroundMode::SolidColor, BackgroundMode::Environment}) {
                scene.environment.background = mode;
                renderWithSamples(gpu.renderer, scene, samples);
                QCOMPARE(gpu.renderer.lastFrame().programsCompiledThisFrame, 0);
            }
        }
    }

    void uncoveringTheSkyCompilesNothing()
    {
        // A first frame filled by the sphere (coverage = the whole frame) already builds the
        // resolve's sky-only program, so pulling the camera back compiles nothing mid-drag.
        for (int samples : {4, 1}) {
            HeadlessRenderer gpu(m_environment);
            SceneDescription scene = skyScene();
            scene.objects.showSphere = true;
            scene.camera.distance = 1.3f;
            renderWithSamples(gpu.renderer, scene, samples);
            QCOMPARE(gpu.renderer.lastFrame().coveredFraction, 1.0);
            scene.camera.distance = 8.0f;
            renderWithSamples(gpu.renderer, scene, samples);
            QVERIFY(gpu.renderer.lastFrame().coveredFraction < 0.5);
            QCOMPARE(gpu.renderer.lastFrame().programsCompiledThisFrame, 0);
        }
    }

    void coverageBoundsChangeNoPixel()
    {
        // Clearing and resolving only inside the draws' projected bounds, with the sky alone around
        // them (and a 1-sample sky without the depth test there), against every sample cleared and
        // resolved: the same bytes on screen and the same HDR image, bit for bit. Scenes: the sphere
        // off to a side and cut by the frame's edge, small in a corner, filling the view (bounds =
        // viewport), behind a blended quad, beside the light's gizmo, and nothing drawn at all.
        ShaderLibrary shaders;
        SceneRenderer bounded(shaders), everything(shaders);
        everything.setCoverageBounds(false);
        for (SceneRenderer* r : {&bounded, &everything}) {
            r->setEnvironment(m_environment);
            r->setModel(quadModel(AlphaMode::Blend, 0.5f, false));
        }
        SceneDescription side = skyScene();
        side.objects.showSphere = true;
        side.objects.sphereTransform.position = glm::vec3(1.6f, 0.4f, 0.0f);
        SceneDescription corner = side;
        corner.objects.sphereTransform.position = glm::vec3(-1.2f, -0.9f, 1.0f);
        corner.objects.sphereTransform.scale = glm::vec3(0.3f);
        SceneDescription filling = side;
        filling.objects.sphereTransform.position = glm::vec3(0.0f);
        filling.camera.distance = 1.3f;
        SceneDescription blended = corner;
        blended.objects.showModel = true;
        blended.objects.modelTransform.position = glm::vec3(0.8f, 0.2f, 0.5f);
        blended.objects.modelTransform.scale = glm::vec3(0.4f);
        SceneDescription gizmo = corner;
        gizmo.light.enabled = true;
        gizmo.light.position = glm::vec3(1.0f, 0.8f, 1.0f);
        SceneDescription empty = skyScene();
        const std::pair<const char*, const SceneDescription*> scenes[] = {
            {"side", &side}, {"corner", &corner}, {"filling", &filling},
            {"blended", &blended}, {"gizmo", &gizmo}, {"nothing drawn", &empty}};
        for (int samples : {4, 1})
            for (const auto& [name, scene] : scenes) {
                const QByteArray what = QByteArray(name) + ", " + QByteArray::number(samples) + " sample(s)";
                // Stale samples outside the bounds must never show: the bounded renderer drew the
                // filling sphere into all of them just before.
                renderFrame(bounded, filling, samples);
                const DisplayFrame a = renderFrame(bounded, *scene, samples);
                const DisplayFrame b = renderFrame(everything, *scene, samples);
                QVERIFY2(a.display == b.display, what);
                QVERIFY2(a.hdr.rgb == b.hdr.rgb, what);
                QCOMPARE(b.stats.coveredFraction, 1.0);
                if (scene == &filling)
                    QVERIFY2(a.stats.coveredFraction == 1.0, what);
                else if (scene == &empty)
                    QVERIFY2(a.stats.coveredFraction == 0.0, what);
                else
                    QVERIFY2(a.stats.coveredFraction > 0.02 && a.stats.coveredFraction < 0.75,
                             what + ": covered " + QByteArray::number(a.stats.coveredFraction));
            }
    }
};

QTEST_GUILESS_MAIN(MultisampleSkyTest)
#include "test_multisample_sky.moc"
