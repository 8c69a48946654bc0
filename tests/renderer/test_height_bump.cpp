// Height as bump (shaders/pbr/bump.glsl, CPU reference renderer/math/bump.h): a height map without
// a normal map changes the shading (HEIGHT_AS_BUMP compiled only then), the rendered change matches
// the CPU reference normal (the same plane with that normal as a normal map shades the same), and
// the sphere's poles stay finite and free of the dark spot with and without vertex tangents.
#include "geometry/primitives.h"
#include "math/bump.h"

#include "support/headless_renderer.h"
#include "support/test_environments.h"
#include "support/test_scenes.h"
#include "support/test_support.h"

#include <OpenImageIO/typedesc.h>

#include <QTest>

#include <cmath>

using namespace lookbench;
using namespace lookbench::test;

namespace {
constexpr int kSize = 96;

double meanAbsDifference(const HdrFrame& a, const HdrFrame& b)
{
    double sum = 0.0;
    for (size_t i = 0; i < a.rgb.size(); ++i)
        sum += std::abs(double(a.rgb[i]) - double(b.rgb[i]));
    return sum / double(a.rgb.size());
}

std::string writeGreyPng(const std::string& path, int width, int height, const std::function<float(int, int)>& value)
{
    std::vector<float> px(size_t(width) * size_t(height) * 3);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            for (int c = 0; c < 3; ++c)
                px[(size_t(y) * size_t(width) + size_t(x)) * 3 + size_t(c)] = value(x, y);
    if (!writeImageFile(path, width, height, 3, OIIO::TypeDesc::UINT8, px))
        qFatal("cannot write %s", path.c_str());
    return path;
}

SceneDescription litScene()
{
    SceneDescription s = bareScene();
    s.light.enabled = true;
    s.light.position = glm::vec3(2.0f, 2.0f, 3.0f);
    s.light.intensity = 20.0f;
    s.material.roughness = 0.35f;
    s.options.msaaSamples = 1;
    return s;
}
} // namespace

class HeightBumpTest : public QObject {
    Q_OBJECT
    std::unique_ptr<HeadlessContext> m_context;
    TempDir m_dir;
    std::string m_bumps;

private slots:
    void initTestCase()
    {
        m_context = requireContext();
        m_bumps = writeGreyPng(m_dir.file("bumps.png"), 128, 128, [](int x, int y) {
            return 0.5f + 0.5f * std::sin(6.2831853f * 8.0f * (x + 0.5f) / 128.0f) *
                              std::sin(6.2831853f * 4.0f * (y + 0.5f) / 128.0f);
        });
    }

    void heightWithoutNormalMapShadesAsBump()
    {
        SceneDescription scene = litScene();
        HeadlessRenderer plainGpu(makeFaceEnvironment(sixColours())), bumpGpu(makeFaceEnvironment(sixColours()));
        const HdrFrame plain = plainGpu.renderHdr(scene, kSize, kSize);
        scene.material.texture(TextureSlot::Height).path = m_bumps;
        const HdrFrame bumped = bumpGpu.renderHdr(scene, kSize, kSize);
        QVERIFY(bumpGpu.renderer.takeTextureErrors().empty());
        QVERIFY(bumpGpu.shaders.anyProgramDefines("HEIGHT_AS_BUMP"));
        QVERIFY(!plainGpu.shaders.anyProgramDefines("HEIGHT_AS_BUMP"));
        QVERIFY(bumped.allFinite());
        const double change = meanAbsDifference(plain, bumped);
        // Strength 0 leaves the normal alone: only the parallax (on an untextured sphere, nothing).
        scene.material.normalStrength = 0.0f;
        const HdrFrame flat = bumpGpu.renderHdr(scene, kSize, kSize);
        const double none = meanAbsDifference(plain, flat);
        qInfo("mean |bump - plain| %.4f, strength 0: %.6f", change, none);
        QVERIFY(change > 0.01);
        QVERIFY(none < 1e-3);

        // With a normal map the normal map decides: no bump program.
        HeadlessRenderer normalGpu(makeFaceEnvironment(sixColours()));
        scene.material.texture(TextureSlot::Normal).path =
            writeGreyPng(m_dir.file("flat_normal.png"), 4, 4, [](int, int) { return 0.5f; });
        normalGpu.renderHdr(scene, 16, 16);
        QVERIFY(normalGpu.shaders.anyProgramDefines("HAS_HEIGHT_MAP"));
        QVERIFY(!normalGpu.shaders.anyProgramDefines("HEIGHT_AS_BUMP"));
    }

    void renderedBumpMatchesTheCpuReferenceNormal()
    {
        // A ramp rising along +u: code value x at texel x, exactly linear under bilinear filtering.
        const int w = 256;
        const std::string ramp = writeGreyPng(m_dir.file("ramp.png"), w, 8, [](int x, int) { return float(x) / 255.0f; });
        const float depth = 0.05f, strength = 4.0f;
        const auto heightAt = [&](glm::vec2 uv) { return uv.x * float(w) / 255.0f - 0.5f / 255.0f; };
        const glm::vec3 n = bumpNormalTangentSpace(heightAt, {0.5f, 0.5f}, {1.0f / float(w), 1.0f / 8.0f}, depth, strength);
        qInfo("CPU reference tangent-space normal %s", str(n).constData());
        QVERIFY(n.x < -0.1f);

        SceneDescription scene = litScene();
        scene.objects.showSphere = false;
        scene.objects.showPlane = true;
        scene.objects.planeTransform = Transform{glm::vec3(0.0f), glm::vec3(0.0f), glm::vec3(1.0f)};
        scene.camera.pitchDegrees = 60.0f;
        scene.camera.distance = 1.2f; // only the plane's middle, away from the ramp's wrap-around
        scene.material.parallaxScale = depth;
        HeadlessRenderer gpu(makeFaceEnvironment(sixColours()));
        const HdrFrame flat = gpu.renderHdr(scene, kSize, kSize);
        scene.material.texture(TextureSlot::Height).path = ramp;
        scene.material.normalStrength = strength;
        const HdrFrame bumped = gpu.renderHdr(scene, kSize, kSize);
        // The same plane shaded with the reference normal (and with it tilted 5% less and more) from a
        // 16-bit normal map (1/65535 per channel).
        scene.material.texture(TextureSlot::Height).path.clear();
        scene.material.normalStrength = 1.0f;
        const auto renderWithNormal = [&](float tilt) {
            const glm::vec3 encoded = glm::normalize(glm::vec3(n.x * tilt, n.y, n.z)) * 0.5f + 0.5f;
            std::vector<float> px;
            for (int i = 0; i < 16; ++i)
                px.insert(px.end(), {encoded.x, encoded.y, encoded.z});
            const std::string path = m_dir.file("normal_" + std::to_string(int(tilt * 100.0f)) + ".png");
            if (!writeImageFile(path, 4, 4, 3, OIIO::TypeDesc::UINT16, px))
                qFatal("cannot write %s", path.c_str());
            scene.material.texture(TextureSlot::Normal).path = path;
            return gpu.renderHdr(scene, kSize, kSize);
        };
        const double error = meanAbsDifference(renderWithNormal(1.0f), bumped);
        const double lessTilt = meanAbsDifference(renderWithNormal(0.95f), bumped);
        const double moreTilt = meanAbsDifference(renderWithNormal(1.05f), bumped);
        QVERIFY(gpu.renderer.takeTextureErrors().empty());
        const double change = meanAbsDifference(flat, bumped);
        qInfo("mean |bump - flat| %.4f; mean |bump - render with the reference normal| %.5f (%.1f%%), "
              "with it tilted 5%% less %.5f, 5%% more %.5f",
              change, error, 100.0 * error / change, lessTilt, moreTilt);
        // The bump render is nearest the reference normal: a slope 5% off is already further. What
        // is left (8% of the change) is per-pixel noise, not a bias: the 8-bit height's mip levels
        // round the ramp, so the one-texel difference varies by a code value from pixel to pixel,
        // and half floats round the result (2^-11 at 0.9).
        QVERIFY(change > 0.01);
        QVERIFY(error < lessTilt && error < moreTilt);
        QVERIFY(error < 0.12 * change);
    }

    void polesShowNoDarkSpotWithAndWithoutVertexTangents()
    {
        // The sphere from straight above and below, its height map as bump and parallax with
        // self-shadowing, with the built-in sphere's vertex tangents and with the same sphere as a
        // model without tangents (the frame from screen-space derivatives).
        auto sphereModel = std::make_shared<ModelData>();
        ModelPrimitive p;
        p.mesh = makeUvSphere(1.0f, 64, 64);
        p.mesh.hasTangents = false;
        sphereModel->primitives.push_back(p);
        sphereModel->materials.push_back(ModelMaterial{});
        sphereModel->primitives[0].material = 0;
        ModelInstance instance;
        instance.primitive = 0;
        sphereModel->instances.push_back(instance);
        sphereModel->boundsMin = glm::vec3(-1.0f);
        sphereModel->boundsMax = glm::vec3(1.0f);
        // Stripes along u: at a pole every stripe meets in one point, where their crevices and
        // parallax shadows would converge into a dark star. The sky's six colours and the light
        // make any normal error show.
        const std::string stripes = writeGreyPng(m_dir.file("stripes.png"), 128, 32, [](int x, int) {
            return 0.5f + 0.5f * std::sin(6.2831853f * 16.0f * (x + 0.5f) / 128.0f);
        });
        for (const bool vertexTangents : {true, false})
            for (const float pitch : {89.0f, -89.0f}) {
                HeadlessRenderer gpu(makeFaceEnvironment(sixColours()));
                SceneDescription scene = litScene();
                scene.light.position = glm::vec3(0.0f, pitch > 0.0f ? 4.0f : -4.0f, 1.0f); // over the pole
                scene.camera.pitchDegrees = pitch;
                scene.material.parallaxScale = 0.08f;
                scene.material.parallaxShadows = true;
                if (!vertexTangents) {
                    gpu.renderer.setModel(sphereModel);
                    scene.objects.showSphere = false;
                    scene.objects.showModel = true;
                    scene.objects.applyMaterialToModel = true;
                }
                const HdrFrame plain = gpu.renderHdr(scene, kSize, kSize);
                scene.material.texture(TextureSlot::Height).path = stripes;
                const HdrFrame f = gpu.renderHdr(scene, kSize, kSize);
                QVERIFY(gpu.renderer.takeTextureErrors().empty());
                QVERIFY(f.allFinite());
                // The pole is the image centre: 5 x 5 pixels there are within 3.5 degrees of it (the
                // sphere's radius is 43 px), where the height's effect has faded out.
                float darkest = 1e9f;
                double meanChange = 0.0;
                for (int y = kSize / 2 - 2; y <= kSize / 2 + 2; ++y)
                    for (int x = kSize / 2 - 2; x <= kSize / 2 + 2; ++x) {
                        const float l = luminance(f.at(x, y)), p0 = luminance(plain.at(x, y));
                        darkest = std::min(darkest, l / p0);
                        meanChange += std::abs(l - p0) / p0 / 25.0;
                    }
                // And the stripes still shade the sphere away from the pole.
                const double elsewhere = meanAbsDifference(plain, f);
                qInfo("pitch %+.0f, vertex tangents %d: at the pole mean relative change %.3f, darkest %.2f of "
                      "the plain sphere; mean change over the frame %.4f",
                      pitch, int(vertexTangents), meanChange, darkest, elsewhere);
                // Most pole pixels are the plain sphere's exactly; the pole's ring of tiny triangles
                // gives a pixel or two their quad's derivatives across two triangles (measured: 0.79
                // of the plain value at worst).
                QVERIFY2(meanChange < 0.05 && darkest > 0.7f, "no dark spot at the pole");
                QVERIFY(elsewhere > 0.005);
            }
    }
};

QTEST_MAIN(HeightBumpTest)
#include "test_height_bump.moc"
