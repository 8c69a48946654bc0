// A look saved and reopened renders the same image: the scene in memory and the one read back from the
// .lookbench file (its material loaded from the file the look names) give the same display bytes and
// the same HDR values, with every kind of look setting off its default; a one-degree camera change
// does show, so the comparison can fail.
#include "material/material_json.h"
#include "scene/look_file.h"
#include "support/headless_renderer.h"
#include "support/test_environments.h"
#include "support/test_support.h"

#include <QTest>

using namespace lookbench;
using namespace lookbench::test;

namespace {
constexpr int kWidth = 160, kHeight = 120;

// A look that changes something in every part the renderer reads.
SceneDescription lookedScene(const Material& material)
{
    SceneDescription s;
    s.material = material;
    s.environment.rotationDegrees = 75.0f;
    s.environment.exposureEV = 0.5f;
    s.environment.intensity = 1.3f;
    s.environment.background = BackgroundMode::BlurredEnvironment;
    s.environment.backgroundBlurRoughness = 0.3f;
    s.light.position = glm::vec3(-1.5f, 2.0f, 2.5f);
    s.light.color = glm::vec3(1.0f, 0.8f, 0.6f);
    s.light.intensity = 12.0f;
    s.extraLights.push_back(PointLight{true, glm::vec3(2.0f, 1.0f, -1.0f), glm::vec3(0.4f, 0.6f, 1.0f), 6.0f});
    s.objects.showPlane = true;
    s.objects.sphereTransform.rotationDegrees = glm::vec3(0.0f, 30.0f, 0.0f);
    s.camera.yawDegrees = 40.0f;
    s.camera.pitchDegrees = 25.0f;
    s.camera.distance = 3.6f;
    s.camera.fovYDegrees = 35.0f;
    s.display.exposureEV = 0.7f;
    s.display.tonemapper = Tonemapper::AgX;
    s.compare.mode = CompareView::Mode::Wipe;
    s.compare.divider = 0.35f;
    s.compare.otherPanes[0].tonemapper = Tonemapper::Reinhard;
    s.options.msaaSamples = 2;
    return s;
}

DisplayFrame renderFresh(const SceneDescription& scene)
{
    HeadlessRenderer gpu(makeFaceEnvironment(sixColours()));
    return gpu.renderDisplay(scene, kWidth, kHeight);
}
} // namespace

class LookRoundTripTest : public QObject {
    Q_OBJECT
    std::unique_ptr<HeadlessContext> m_context;
  private slots:
    void initTestCase() { m_context = requireContext(); }

    void reopenedLookRendersTheSameImage()
    {
        TempDir dir;
        const std::string materialPath = builtInPresetJson("bricks"); // textures and parallax
        std::string error;
        const auto material = loadMaterial(materialPath, &error);
        QVERIFY2(material && material->missingTextures.empty(), error.c_str());

        LookDocument look;
        look.scene = lookedScene(material->material);
        look.materialPath = materialPath;
        const std::string lookPath = dir.file("bricks.lookbench");
        QCOMPARE(saveLook(look, lookPath), std::string());

        auto reopened = loadLook(lookPath, &error);
        QVERIFY2(reopened, error.c_str());
        QCOMPARE(reopened->materialPath, materialPath);
        const auto reopenedMaterial = loadMaterial(reopened->materialPath, &error);
        QVERIFY2(reopenedMaterial, error.c_str());
        reopened->scene.material = reopenedMaterial->material;

        const DisplayFrame before = renderFresh(look.scene);
        const DisplayFrame after = renderFresh(reopened->scene);
        QCOMPARE(after.display.size(), size_t(kWidth) * kHeight * 4);
        QVERIFY(after.display == before.display);
        QVERIFY(after.hdr.rgb == before.hdr.rgb);
        // Not a black or flat frame: the comparison is between real images.
        long long sum = 0;
        for (std::uint8_t v : after.display)
            sum += v;
        QVERIFY2(sum > 20LL * kWidth * kHeight, QByteArray::number(sum));

        // A one-degree camera change shows in the bytes, so equality above means something.
        SceneDescription turned = reopened->scene;
        turned.camera.yawDegrees += 1.0f;
        QVERIFY(renderFresh(turned).display != before.display);
    }
};

QTEST_GUILESS_MAIN(LookRoundTripTest)
#include "test_look_round_trip.moc"
