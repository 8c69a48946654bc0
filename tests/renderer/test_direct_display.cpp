// Direct display (render/scene_renderer.h): a 1-sample frame whose display is exposure + a built-in
// tonemapper + sRGB goes straight from the forward pass to the 8-bit target. These tests compare it
// byte for byte with the same frame through the HDR target and the display pass, check that an HDR
// read afterwards gets the HDR frame, and that every other case keeps the two-pass path.
#include "support/headless_renderer.h"
#include "support/test_environments.h"
#include "support/test_scenes.h"
#include "support/test_support.h"

#include <QTest>

#include <algorithm>
#include <cstdlib>

using namespace lookbench;
using namespace lookbench::test;

namespace {
constexpr int kWidth = 96, kHeight = 64;
// The two-pass path stores each pixel as half floats (11 significant bits, 2^-11 relative) before
// the display pass; the direct path keeps 24 bits. After the tonemapper and sRGB that moves a value
// by far less than one 8-bit step (1/255), so a byte can differ by one where the exact value lies
// that close to a rounding boundary, and never by more. On these scenes 0.2-0.7 % of bytes do; 5 %
// leaves room for steeper tonemappers while a missing exposure or encoding changes nearly all of them.
constexpr int kMaxByteDifference = 1;
constexpr double kMaxDifferingFraction = 0.05;

// A target of the frame's size; bytes() keeps GL's row order, as the glReadPixels compared with it.
struct Target : ColourTarget {
    Target(GLenum format = GL_RGBA8) : ColourTarget(kWidth, kHeight, format) {}
};

// Sphere, ground plane and the light's gizmo in view, over a six-colour sky bright enough for the
// tonemappers' shoulders; one sample, so the direct path may be taken.
SceneDescription directScene()
{
    SceneDescription s = bareScene();
    s.options.msaaSamples = 1;
    s.objects.showPlane = true;
    s.light.enabled = true;
    s.light.position = glm::vec3(0.7f, 0.5f, 1.6f); // between the sphere and the camera, on screen
    s.light.intensity = 8.0f;
    s.environment.intensity = 3.0f;
    s.display.exposureEV = 0.5f;
    s.display.whitePoint = 3.0f;
    return s;
}

struct Comparison {
    int maxDifference = 0;
    double differingFraction = 0.0;
    int distinctValues = 0; // of the reference's red channel: the picture is not flat
};

Comparison compareBytes(const std::vector<unsigned char>& got, const std::vector<unsigned char>& reference)
{
    Comparison c;
    size_t differing = 0;
    std::vector<bool> seen(256, false);
    for (size_t i = 0; i < got.size(); ++i) {
        const int d = std::abs(int(got[i]) - int(reference[i]));
        c.maxDifference = std::max(c.maxDifference, d);
        differing += d != 0;
        if (i % 4 == 0 && !seen[reference[i]]) {
            seen[reference[i]] = true;
            ++c.distinctValues;
        }
    }
    c.differingFraction = double(differing) / double(got.size());
    return c;
}

QByteArray describe(const Comparison& c)
{
    return "max byte difference " + QByteArray::number(c.maxDifference) + ", differing " +
           QByteArray::number(100.0 * c.differingFraction, 'f', 2) + " %, distinct values " +
           QByteArray::number(c.distinctValues);
}

} // namespace

class DirectDisplayTest : public QObject {
    Q_OBJECT
    std::unique_ptr<HeadlessContext> m_context;
    std::shared_ptr<EnvironmentMaps> m_environment;

    // The frame through the direct path and through the HDR target + display pass.
    Comparison directAgainstTwoPass(const SceneDescription& scene)
    {
        ShaderLibrary shaders;
        SceneRenderer direct(shaders), twoPass(shaders);
        direct.setEnvironment(m_environment);
        twoPass.setEnvironment(m_environment);
        twoPass.setDirectDisplay(false);
        const Target a, b;
        direct.render(scene, a.target());
        twoPass.render(scene, b.target());
        if (!direct.lastFrame().directDisplay || twoPass.lastFrame().directDisplay)
            QTest::qFail("the frames did not take the paths under comparison", __FILE__, __LINE__);
        return compareBytes(a.bytes(), b.bytes());
    }

private slots:
    void initTestCase()
    {
        m_context = requireContext();
        m_environment = makeFaceEnvironment(sixColours());
    }

    void directFrameMatchesTheDisplayPassForEveryTonemapper()
    {
        for (Tonemapper t : allTonemappers()) {
            SceneDescription scene = directScene();
            scene.display.tonemapper = t;
            const Comparison c = directAgainstTwoPass(scene);
            const QByteArray what = QByteArray(tonemapperName(t).data()) + ": " + describe(c);
            qInfo("%s", what.constData());
            QVERIFY2(c.maxDifference <= kMaxByteDifference, what);
            QVERIFY2(c.differingFraction <= kMaxDifferingFraction, what);
            QVERIFY2(c.distinctValues >= 16, what);
        }
    }

    void directFrameMatchesForEveryBackgroundAndWithoutEnvironment()
    {
        for (BackgroundMode mode :
             {BackgroundMode::Environment, BackgroundMode::BlurredEnvironment, BackgroundMode::SolidColor}) {
            SceneDescription scene = directScene();
            scene.environment.background = mode;
            scene.environment.backgroundColor = glm::vec3(0.3f, 0.6f, 2.0f);
            const Comparison c = directAgainstTwoPass(scene);
            QVERIFY2(c.maxDifference <= kMaxByteDifference && c.differingFraction <= kMaxDifferingFraction,
                     QByteArray::number(int(mode)) + ": " + describe(c));
        }
        // No environment: black sky and no image-based light, the point light alone.
        ShaderLibrary shaders;
        SceneRenderer direct(shaders), twoPass(shaders);
        twoPass.setDirectDisplay(false);
        const Target a, b;
        direct.render(directScene(), a.target());
        twoPass.render(directScene(), b.target());
        QVERIFY(direct.lastFrame().directDisplay);
        const Comparison c = compareBytes(a.bytes(), b.bytes());
        QVERIFY2(c.maxDifference <= kMaxByteDifference && c.distinctValues >= 8, describe(c));
    }

    // The direct skybox takes the display exposure through its scales (uSky) rather than per pixel:
    // a sky-only view, dim enough to stay below the tonemappers' shoulders, under a turned
    // environment and a non-zero exposure, for every background. Applying the exposure twice or not
    // at all moves every sky byte by many steps.
    void skyTakesTheExposureOnceInEveryBackground()
    {
        for (BackgroundMode mode :
             {BackgroundMode::Environment, BackgroundMode::BlurredEnvironment, BackgroundMode::SolidColor}) {
            SceneDescription scene = bareScene();
            scene.options.msaaSamples = 1;
            scene.objects.showSphere = false;
            scene.light.enabled = false;
            scene.camera.yawDegrees = 35.0f;
            scene.camera.pitchDegrees = 25.0f;
            scene.environment.rotationDegrees = 30.0f;
            scene.environment.intensity = 0.15f;
            scene.environment.background = mode;
            scene.environment.backgroundColor = glm::vec3(0.05f, 0.1f, 0.2f);
            scene.display.exposureEV = 1.5f;
            for (Tonemapper t : {Tonemapper::PbrNeutral, Tonemapper::Reinhard}) {
                scene.display.tonemapper = t;
                const Comparison c = directAgainstTwoPass(scene);
                const QByteArray what =
                    QByteArray::number(int(mode)) + " " + tonemapperName(t).data() + ": " + describe(c);
                QVERIFY2(c.maxDifference <= kMaxByteDifference && c.differingFraction <= kMaxDifferingFraction, what);
                QVERIFY2(c.distinctValues >= (mode == BackgroundMode::SolidColor ? 1 : 3), what);
            }
            // The HDR read of the same frame is scene-linear: the display exposure is not in it.
            HeadlessRenderer gpu(m_environment);
            const HdrFrame exposed = gpu.renderHdr(scene, kWidth, kHeight);
            scene.display.exposureEV = 0.0f;
            const HdrFrame unexposed = gpu.renderHdr(scene, kWidth, kHeight);
            QVERIFY2(exposed.rgb == unexposed.rgb, QByteArray::number(int(mode)));
        }
    }

    void aRenderbufferTargetIsDrawnDirectlyToo()
    {
        ShaderLibrary shaders;
        SceneRenderer direct(shaders), twoPass(shaders);
        direct.setEnvironment(m_environment);
        twoPass.setEnvironment(m_environment);
        twoPass.setDirectDisplay(false);
        gl::Renderbuffer colour = gl::createRenderbuffer();
        glNamedRenderbufferStorage(colour.id(), GL_RGBA8, kWidth, kHeight);
        gl::Framebuffer fbo = gl::createFramebuffer();
        glNamedFramebufferRenderbuffer(fbo.id(), GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour.id());
        direct.render(directScene(), RenderTarget{fbo.id(), kWidth, kHeight});
        QVERIFY(direct.lastFrame().directDisplay);
        std::vector<unsigned char> got(size_t(kWidth) * kHeight * 4);
        glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo.id());
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
        glReadPixels(0, 0, kWidth, kHeight, GL_RGBA, GL_UNSIGNED_BYTE, got.data());
        const Target reference;
        twoPass.render(directScene(), reference.target());
        const Comparison c = compareBytes(got, reference.bytes());
        QVERIFY2(c.maxDifference <= kMaxByteDifference && c.differingFraction <= kMaxDifferingFraction &&
                     c.distinctValues >= 16,
                 describe(c));
    }

    void hdrReadAfterADirectFrameIsTheHdrFrame()
    {
        ShaderLibrary shaders;
        SceneRenderer direct(shaders), twoPass(shaders);
        direct.setEnvironment(m_environment);
        twoPass.setEnvironment(m_environment);
        twoPass.setDirectDisplay(false);
        const Target a, b, other;
        const SceneDescription scene = directScene();
        direct.render(scene, a.target());
        twoPass.render(scene, b.target());
        const FrameStats stats = direct.lastFrame();
        const std::vector<unsigned char> shown = a.bytes();
        QVERIFY(stats.directDisplay);

        // The read renders the HDR frame behind the caller's back: the caller's framebuffer binding
        // and viewport, the frame's stats and the picture already shown stay as they were.
        glBindFramebuffer(GL_FRAMEBUFFER, other.fbo.id());
        glViewport(3, 4, 5, 6);
        glEnable(GL_SCISSOR_TEST);
        int w = 0, h = 0;
        const std::vector<float> hdr = direct.readHdrPixels(&w, &h);
        QVERIFY(glIsEnabled(GL_SCISSOR_TEST));
        glDisable(GL_SCISSOR_TEST);
        GLint bound = 0, viewport[4] = {};
        glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &bound);
        glGetIntegerv(GL_VIEWPORT, viewport);
        QCOMPARE(GLuint(bound), other.fbo.id());
        QCOMPARE(viewport[0], 3);
        QCOMPARE(viewport[3], 6);
        QCOMPARE(direct.lastFrame().directDisplay, true);
        QCOMPARE(direct.lastFrame().drawCalls, stats.drawCalls);
        QVERIFY(a.bytes() == shown);

        // The same HDR pipeline made both: identical floats, not just close ones.
        QCOMPARE(w, kWidth);
        QCOMPARE(h, kHeight);
        const std::vector<float> reference = twoPass.readHdrPixels(nullptr, nullptr);
        QCOMPARE(hdr.size(), reference.size());
        QVERIFY(hdr == reference);
        QVERIFY(*std::max_element(hdr.begin(), hdr.end()) > 0.5f);
        // Read twice, rendered once: the second read is the same texture.
        QVERIFY(direct.readHdrPixels(nullptr, nullptr) == hdr);
    }

    void everyOtherCaseKeepsTheTwoPassPath()
    {
        struct Case {
            const char* name;
            std::function<void(SceneDescription&)> edit;
        };
        const std::vector<Case> cases = {
            {"4x MSAA", [](SceneDescription& s) { s.options.msaaSamples = 4; }},
            {"wipe comparison", [](SceneDescription& s) { s.compare.mode = CompareView::Mode::Wipe; }},
            {"false colour view", [](SceneDescription& s) { s.display.view = DisplayView::FalseColour; }},
            {"clipping view", [](SceneDescription& s) { s.display.view = DisplayView::Clipping; }},
            {"gamma encoding", [](SceneDescription& s) { s.display.encoding = DisplayEncoding::Gamma; }},
            {"no encoding", [](SceneDescription& s) { s.display.encode = false; }},
        };
        HeadlessRenderer gpu(m_environment);
        const Target target;
        gpu.renderer.render(directScene(), target.target());
        QVERIFY(gpu.renderer.lastFrame().directDisplay);
        for (const Case& c : cases) {
            SceneDescription scene = directScene();
            c.edit(scene);
            gpu.renderer.render(scene, target.target());
            QVERIFY2(!gpu.renderer.lastFrame().directDisplay, c.name);
        }

        // A float target: its values would be cut to 8 bits.
        const Target floatTarget(GL_RGBA16F);
        gpu.renderer.render(directScene(), floatTarget.target());
        QVERIFY(!gpu.renderer.lastFrame().directDisplay);
        // A multisampled colour buffer, and one larger than the frame.
        for (int samples : {4, 1}) {
            gl::Renderbuffer colour = gl::createRenderbuffer();
            const int extra = samples == 1 ? 8 : 0;
            glNamedRenderbufferStorageMultisample(colour.id(), samples, GL_RGBA8, kWidth + extra, kHeight);
            gl::Framebuffer fbo = gl::createFramebuffer();
            glNamedFramebufferRenderbuffer(fbo.id(), GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour.id());
            gpu.renderer.render(directScene(), RenderTarget{fbo.id(), kWidth, kHeight});
            QVERIFY2(!gpu.renderer.lastFrame().directDisplay, samples == 1 ? "larger buffer" : "multisampled buffer");
        }
        // A blended material composites in scene-linear light.
        gpu.renderer.setModel(quadModel(AlphaMode::Blend, 0.5f, false));
        gpu.renderer.render(directScene(), target.target());
        QVERIFY(!gpu.renderer.lastFrame().directDisplay);
        gpu.renderer.setModel(nullptr);
        gpu.renderer.render(directScene(), target.target());
        QVERIFY(gpu.renderer.lastFrame().directDisplay);
        // Switched off.
        gpu.renderer.setDirectDisplay(false);
        gpu.renderer.render(directScene(), target.target());
        QVERIFY(!gpu.renderer.lastFrame().directDisplay);
    }

    void theResolveWritesMultisampledFramesDisplayed()
    {
        ShaderLibrary shaders;
        SceneRenderer displayed(shaders), hdrPath(shaders);
        for (SceneRenderer* r : {&displayed, &hdrPath}) {
            r->setEnvironment(m_environment);
            r->setModel(quadModel(AlphaMode::Blend, 0.5f, false)); // blending is resolved like the rest
        }
        hdrPath.setDirectDisplay(false);
        SceneDescription scene = directScene();
        scene.options.msaaSamples = 4;
        scene.objects.showModel = true;
        const Target a, b;
        displayed.render(scene, a.target());
        hdrPath.render(scene, b.target());
        QVERIFY(displayed.lastFrame().displayResolved);
        QVERIFY(!displayed.lastFrame().directDisplay);
        QVERIFY(!hdrPath.lastFrame().displayResolved);
        // The same resolve; the HDR path rounds its result to half floats before the display pass.
        const Comparison c = compareBytes(a.bytes(), b.bytes());
        QVERIFY2(c.maxDifference <= kMaxByteDifference && c.differingFraction <= kMaxDifferingFraction &&
                     c.distinctValues >= 16,
                 describe(c));
        // The resolved HDR texture is made by the first HDR read: the HDR path's own floats.
        glEnable(GL_SCISSOR_TEST);
        glScissor(0, 0, 1, 1); // a resolve draw obeys the scissor; the read must not
        const std::vector<float> hdr = displayed.readHdrPixels(nullptr, nullptr);
        QVERIFY(glIsEnabled(GL_SCISSOR_TEST));
        glDisable(GL_SCISSOR_TEST);
        QVERIFY(hdr == hdrPath.readHdrPixels(nullptr, nullptr));
        // A comparison needs the resolved texture, as before.
        scene.compare.mode = CompareView::Mode::Wipe;
        displayed.render(scene, a.target());
        QVERIFY(!displayed.lastFrame().displayResolved);
    }

    void exposureIsAUniformAndTheTonemapperAPermutation()
    {
        HeadlessRenderer gpu(m_environment);
        const Target target;
        SceneDescription scene = directScene();
        gpu.renderer.render(scene, target.target());
        const std::vector<unsigned char> before = target.bytes();
        scene.display.exposureEV = -1.0f;
        scene.display.whitePoint = 6.0f;
        gpu.renderer.render(scene, target.target());
        QVERIFY(gpu.renderer.lastFrame().directDisplay);
        QCOMPARE(gpu.renderer.lastFrame().programsCompiledThisFrame, 0);
        QVERIFY(target.bytes() != before);
        scene.display.tonemapper = Tonemapper::AgX;
        gpu.renderer.render(scene, target.target());
        QVERIFY(gpu.renderer.lastFrame().directDisplay);
        QVERIFY(gpu.renderer.lastFrame().programsCompiledThisFrame > 0);
        QVERIFY(gpu.shaders.anyProgramDefines("DIRECT_DISPLAY"));
    }
};

QTEST_GUILESS_MAIN(DirectDisplayTest)
#include "test_direct_display.moc"
