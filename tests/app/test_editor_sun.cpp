// The Environment panel's "Split sun" (issue 22, docs/hdri-sun.md) end to end: on a sun-and-sky HDRI
// (math/sun_sky.h, a 0.5 degree sun 40 degrees up, written to the test's folder) the panel shows the
// detected sun; ticking the box stores splitSun in the document, re-bakes the environment with the
// sun split off (the maps carry it as a directional light) and changes the viewport's frame (the
// sun's shadow on the ground); undo restores both. sunset.exr shows its sun; studio.exr "no sun
// found". A look saved with it reads it back.
#include "editor/document/scene_document.h"
#include "editor/editor_main.h"
#include "editor/main_window.h"
#include "editor/panels/environment_panel.h"
#include "editor/viewport/environment_loader.h"
#include "editor/viewport/viewport_widget.h"
#include "math/sun_sky.h"
#include "scene/look_file.h"
#include "support/editor/editor_fixture.h"
#include "support/test_support.h"

#include <QCheckBox>
#include <QDir>
#include <QFileInfo>
#include <QTest>

#include <OpenImageIO/typedesc.h>

using namespace lookbench;
using namespace lookbench::editor;

namespace {
constexpr int kW = 160, kH = 120;
}

class EditorSunTest : public QObject {
    Q_OBJECT
    test::EditorFixture m_editor;

    MainWindow* window() { return m_editor.window(); }
    SceneDocument* doc() { return m_editor.document(); }

    bool waitForBake(bool split)
    {
        return QTest::qWaitFor(
            [&] {
                return !window()->environmentLoader()->isBusy() && m_editor.viewport()->hasEnvironment() &&
                       m_editor.viewport()->splitSunShown() == split;
            },
            180000);
    }

private slots:
    void initTestCase() { QVERIFY(m_editor.open()); }

    void splitSunChangesTheEnvironmentAndTheImage()
    {
        // The sun behind the sphere (world azimuth -90 degrees: toward -z), so its shadow falls toward the camera.
        SunSky sky;
        sky.sunDirection = glm::vec3(std::cos(glm::radians(40.0f)) * std::cos(glm::radians(-90.0f)), std::sin(glm::radians(40.0f)),
                                     std::cos(glm::radians(40.0f)) * std::sin(glm::radians(-90.0f)));
        const HdrImage image = makeSunSky(sky, 512, 256);
        std::vector<float> pixels;
        for (const glm::vec3& p : image.pixels)
            pixels.insert(pixels.end(), {p.r, p.g, p.b});
        const QString path = m_editor.filePath("sun_sky.exr");
        QVERIFY(test::writeImageFile(path.toStdString(), image.width, image.height, 3, OIIO::TypeDesc::FLOAT, pixels));
        window()->openHdri(path);
        QVERIFY(QTest::qWaitFor([&] { return window()->environmentLoader()->bakedPath() == path; }, 180000));
        QVERIFY(waitForBake(false));
        EnvironmentPanel* panel = window()->environmentPanel();
        QVERIFY2(panel->sunText().startsWith("Sun: sun 40.0 deg up"), qPrintable(panel->sunText()));
        doc()->edit("test", [](SceneDescription& s) {
            s.objects.showPlane = true;
            s.camera.pitchDegrees = 35.0f;
            s.light.enabled = false;
        });
        const test::HdrFrame before = m_editor.renderHdr(kW, kH);

        QVERIFY(!panel->splitSunBox()->isChecked());
        panel->splitSunBox()->click();
        QVERIFY(doc()->scene().environment.splitSun);
        QVERIFY(waitForBake(true));
        const test::HdrFrame after = m_editor.renderHdr(kW, kH);
        int changed = 0;
        for (int y = 0; y < kH; ++y)
            for (int x = 0; x < kW; ++x) {
                const float a = test::luminance(before.at(x, y)), b = test::luminance(after.at(x, y));
                changed += std::abs(b - a) > 0.02f * std::max(a, 0.05f);
            }
        qInfo("split sun: %d of %d pixels changed by more than 2 %%", changed, kW * kH);
        QVERIFY2(changed > 200, qPrintable(QString::number(changed)));

        // Undo: the document, the box and the bake go back.
        doc()->undoStack()->undo();
        QVERIFY(!doc()->scene().environment.splitSun);
        QVERIFY(!panel->splitSunBox()->isChecked());
        QVERIFY(waitForBake(false));
        const test::HdrFrame undone = m_editor.renderHdr(kW, kH);
        double worst = 0.0;
        for (int y = 0; y < kH; ++y)
            for (int x = 0; x < kW; ++x)
                worst = std::max(worst, double(std::abs(test::luminance(undone.at(x, y)) - test::luminance(before.at(x, y)))));
        QVERIFY2(worst < 1e-3, qPrintable(QString::number(worst)));

        // The sun's shadow box follows the split.
        QVERIFY(!panel->sunShadowsBox()->isEnabled());
        panel->splitSunBox()->click();
        QVERIFY(panel->sunShadowsBox()->isEnabled());
        panel->sunShadowsBox()->click();
        QVERIFY(!doc()->scene().environment.sunShadows);
        doc()->undoStack()->undo();
        QVERIFY(doc()->scene().environment.sunShadows);
    }

    void shippedHdrisShowWhatTheyHave()
    {
        const QDir shipped = QFileInfo(defaultHdriPath()).dir();
        window()->openHdri(shipped.filePath("sunset.exr"));
        QVERIFY(QTest::qWaitFor([&] { return window()->environmentLoader()->bakedPath() == shipped.filePath("sunset.exr"); }, 180000));
        QVERIFY2(window()->environmentPanel()->sunText().startsWith("Sun: sun 3.3 deg up"),
                 qPrintable(window()->environmentPanel()->sunText()));
        window()->openHdri(shipped.filePath("studio.exr"));
        QVERIFY(QTest::qWaitFor([&] { return window()->environmentLoader()->bakedPath() == shipped.filePath("studio.exr"); }, 180000));
        QVERIFY2(window()->environmentPanel()->sunText().startsWith("No sun found"),
                 qPrintable(window()->environmentPanel()->sunText()));
    }

    void lookDocumentKeepsSplitSun()
    {
        LookDocument look;
        look.scene.environment.splitSun = true;
        look.scene.environment.sunShadows = false;
        const std::string path = m_editor.filePath("sun.lookbench").toStdString();
        QCOMPARE(saveLook(look, path), std::string());
        std::string error;
        const auto back = loadLook(path, &error);
        QVERIFY2(back, error.c_str());
        QVERIFY(back->scene.environment.splitSun);
        QVERIFY(!back->scene.environment.sunShadows);
    }
};

// The editor's GL 4.5 core format must be the default before QTEST_MAIN makes the application.
Q_CONSTRUCTOR_FUNCTION(configureSurfaceFormat)
QTEST_MAIN(EditorSunTest)
#include "test_editor_sun.moc"
