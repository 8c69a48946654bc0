// Height and normal maps on the ground plane: parallax occlusion changes what the plane shows (and
// compiles only when a height map is present), a flat-top height map changes nothing, self-shadowing
// darkens, and the normal map's tangent frame and green convention point where CONVENTIONS.md says.
#include "support/headless_renderer.h"
#include "support/test_environments.h"
#include "support/test_scenes.h"
#include "support/test_support.h"

#include <OpenImageIO/imageio.h>

#include <QTest>

#include <cmath>
#include <functional>

using namespace lookbench;
using namespace lookbench::test;

namespace {
constexpr int kSize = 96;
constexpr int kTex = 128;

// Writes an 8-bit RGB PNG whose pixel (x, y) (y from the top) is f(u, v).
std::string writePng(const std::string& path, const std::function<glm::vec3(float, float)>& f)
{
    std::vector<unsigned char> px(size_t(kTex) * kTex * 3);
    for (int y = 0; y < kTex; ++y)
        for (int x = 0; x < kTex; ++x) {
            const glm::vec3 c = glm::clamp(f((x + 0.5f) / kTex, (y + 0.5f) / kTex), 0.0f, 1.0f);
            for (int k = 0; k < 3; ++k)
                px[(size_t(y) * kTex + size_t(x)) * 3 + size_t(k)] = (unsigned char)std::lround(c[k] * 255.0f);
        }
    auto out = OIIO::ImageOutput::create(path);
    OIIO::ImageSpec spec(kTex, kTex, 3, OIIO::TypeDesc::UINT8);
    if (!out || !out->open(path, spec) || !out->write_image(OIIO::TypeDesc::UINT8, px.data()) || !out->close())
        qFatal("cannot write %s", path.c_str());
    return path;
}

SceneDescription planeScene()
{
    SceneDescription s = bareScene();
    s.objects.showSphere = false;
    s.objects.showPlane = true;
    s.camera.target = glm::vec3(0.0f, -1.0f, 0.0f);
    s.camera.pitchDegrees = 35.0f;
    s.camera.distance = 2.5f;
    s.material.roughness = 0.6f;
    return s;
}

double meanAbsDifference(const HdrFrame& a, const HdrFrame& b)
{
    double sum = 0.0;
    for (size_t i = 0; i < a.rgb.size(); ++i)
        sum += std::abs(double(a.rgb[i]) - double(b.rgb[i]));
    return sum / double(a.rgb.size());
}

double meanValue(const HdrFrame& a)
{
    double sum = 0.0;
    for (float v : a.rgb)
        sum += v;
    return sum / double(a.rgb.size());
}
} // namespace

class SceneParallaxTest : public QObject {
    Q_OBJECT
    std::unique_ptr<HeadlessContext> m_context;
    TempDir m_dir;
    std::string m_checker, m_bumps, m_flatTop, m_normalUpGl, m_normalUpDx, m_normalRight;

private slots:
    void initTestCase()
    {
        m_context = requireContext();
        m_checker = writePng(m_dir.file("checker.png"), [](float u, float v) {
            return glm::vec3((int(u * 8.0f) + int(v * 8.0f)) % 2 ? 0.9f : 0.1f);
        });
        m_bumps = writePng(m_dir.file("bumps.png"), [](float u, float v) {
            return glm::vec3(0.5f + 0.5f * std::sin(6.2831853f * 4.0f * u) * std::sin(6.2831853f * 4.0f * v));
        });
        m_flatTop = writePng(m_dir.file("flat.png"), [](float, float) { return glm::vec3(1.0f); });
        // Tangent-space normals tilted toward +Y (the image's top) in each convention, and toward +X.
        m_normalUpGl = writePng(m_dir.file("up_gl.png"), [](float, float) { return glm::vec3(0.5f, 0.8f, 0.9f); });
        m_normalUpDx = writePng(m_dir.file("up_dx.png"), [](float, float) { return glm::vec3(0.5f, 0.2f, 0.9f); });
        m_normalRight = writePng(m_dir.file("right.png"), [](float, float) { return glm::vec3(0.8f, 0.5f, 0.9f); });
    }

    void heightMapChangesThePlane()
    {
        SceneDescription scene = planeScene();
        scene.material.texture(TextureSlot::BaseColor).path = m_checker;
        scene.material.parallaxScale = 0.08f;
        std::vector<std::string> errors;
        // A renderer and shader library each, so each one's programs say what its frame compiled.
        const auto renderWith = [&](const std::string& height, HeadlessRenderer& gpu) {
            scene.material.texture(TextureSlot::Height).path = height;
            HdrFrame f = gpu.renderHdr(scene, kSize, kSize);
            for (auto& e : gpu.renderer.takeTextureErrors())
                errors.push_back(e);
            return f;
        };
        HeadlessRenderer plainGpu(makeFaceEnvironment(sixColours())), bumpGpu(makeFaceEnvironment(sixColours())),
            flatGpu(makeFaceEnvironment(sixColours()));
        const HdrFrame plain = renderWith("", plainGpu);
        const HdrFrame bumps = renderWith(m_bumps, bumpGpu);
        const HdrFrame flat = renderWith(m_flatTop, flatGpu);
        QVERIFY2(errors.empty(), errors.empty() ? "" : errors.front().c_str());
        QVERIFY(!plainGpu.shaders.anyProgramDefines("HAS_HEIGHT_MAP"));
        QVERIFY(bumpGpu.shaders.anyProgramDefines("HAS_HEIGHT_MAP"));
        QVERIFY(plain.allFinite() && bumps.allFinite() && flat.allFinite());
        const double changed = meanAbsDifference(plain, bumps);
        const double unchanged = meanAbsDifference(plain, flat);
        qInfo("mean |bumps - plain| %.4f, |flat top - plain| %.6f, mean %.4f", changed, unchanged, meanValue(plain));
        // The checker shifts under the bumps by up to 0.08 UV (over half a checker cell): a large
        // change. A height of 1 everywhere is the top surface, no shift at all; what is left is
        // half-float rounding of identical arithmetic.
        QVERIFY(changed > 0.05 * meanValue(plain));
        QVERIFY(unchanged < 1e-4);
    }

    void selfShadowingDarkens()
    {
        SceneDescription scene = planeScene();
        scene.material.texture(TextureSlot::Height).path = m_bumps;
        scene.material.parallaxScale = 0.1f;
        scene.light.enabled = true;
        scene.light.position = glm::vec3(4.0f, 0.0f, 0.0f); // low, across the plane: long shadows
        scene.light.intensity = 40.0f;
        HeadlessRenderer gpu;
        const HdrFrame lit = gpu.renderHdr(scene, kSize, kSize);
        scene.material.parallaxShadows = true;
        const HdrFrame shadowed = gpu.renderHdr(scene, kSize, kSize);
        QVERIFY(gpu.shaders.anyProgramDefines("PARALLAX_SHADOWS"));
        qInfo("mean lit %.4f shadowed %.4f", meanValue(lit), meanValue(shadowed));
        QVERIFY(meanValue(shadowed) < 0.9 * meanValue(lit));
        QVERIFY(shadowed.allFinite());
    }

    void greenFlipFollowsTheConvention()
    {
        // An OpenGL map tilted toward +Y and a DirectX map storing the same normal (green inverted)
        // must shade identically; both differ from no map.
        SceneDescription scene = planeScene();
        scene.light.enabled = true;
        scene.light.position = glm::vec3(0.0f, 0.5f, -3.0f);
        HeadlessRenderer gpu(makeFaceEnvironment(sixColours()));
        const HdrFrame none = gpu.renderHdr(scene, kSize, kSize);
        scene.material.texture(TextureSlot::Normal).path = m_normalUpGl;
        const HdrFrame gl = gpu.renderHdr(scene, kSize, kSize);
        scene.material.texture(TextureSlot::Normal).path = m_normalUpDx;
        scene.material.normalConvention = NormalConvention::DirectX;
        const HdrFrame dx = gpu.renderHdr(scene, kSize, kSize);
        QVERIFY(gpu.shaders.anyProgramDefines("HAS_VERTEX_TANGENTS"));
        QVERIFY(meanAbsDifference(none, gl) > 0.01 * meanValue(none));
        // 8-bit normals 0.8 and 0.2 are 204/255 and 51/255: exactly mirrored about 127.5/255.
        QVERIFY2(meanAbsDifference(gl, dx) < 1e-4, qPrintable(QString::number(meanAbsDifference(gl, dx))));
    }

    void tangentFramePointsAlongUAndImageUp()
    {
        // On the plane +u is +X and the image's top is -Z. A normal tilted toward +X catches a light
        // on the +X side more than one on the -X side; a normal tilted toward the image's top catches
        // a light at -Z more than one at +Z.
        SceneDescription scene = planeScene();
        scene.light.enabled = true;
        scene.material.baseColor = glm::vec3(0.8f);
        scene.material.roughness = 0.9f;
        HeadlessRenderer gpu;
        const auto meanWithLight = [&](const std::string& map, const glm::vec3& light) {
            scene.material.texture(TextureSlot::Normal).path = map;
            scene.light.position = light;
            return meanValue(gpu.renderHdr(scene, kSize, kSize));
        };
        const double rightLit = meanWithLight(m_normalRight, {3.0f, 0.0f, 0.0f});
        const double leftLit = meanWithLight(m_normalRight, {-3.0f, 0.0f, 0.0f});
        const double farLit = meanWithLight(m_normalUpGl, {0.0f, 0.0f, -4.0f});
        const double nearLit = meanWithLight(m_normalUpGl, {0.0f, 0.0f, 4.0f});
        qInfo("right-tilted: light +X %.4f, -X %.4f; up-tilted: light -Z %.4f, +Z %.4f", rightLit, leftLit, farLit,
              nearLit);
        QVERIFY(rightLit > 1.2 * leftLit);
        QVERIFY(farLit > 1.2 * nearLit);
    }
};

QTEST_GUILESS_MAIN(SceneParallaxTest)
#include "test_scene_parallax.moc"
