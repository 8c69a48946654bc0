// The Objects dock's "Shadow catcher" (issue 22) end to end: the check box reaches the document, the
// viewport's ground turns into the background away from the sphere (solid background: its colour),
// the shadow under the sphere stays darker than it, the box follows undo and is off without a plane.
#include "editor/document/scene_document.h"
#include "editor/editor_main.h"
#include "editor/main_window.h"
#include "editor/panels/object_panel.h"
#include "support/editor/editor_fixture.h"
#include "support/test_support.h"

#include <QCheckBox>
#include <QTest>

using namespace lookbench;
using namespace lookbench::editor;

namespace {
constexpr int kW = 160, kH = 120;
const glm::vec3 kBackground(0.25f, 0.5f, 0.75f);
}

class EditorShadowCatcherTest : public QObject {
    Q_OBJECT
    test::EditorFixture m_editor;

    MainWindow* window() { return m_editor.window(); }
    SceneDocument* doc() { return m_editor.document(); }

private slots:
    void initTestCase() { QVERIFY(m_editor.open()); }

    void catcherShowsTheBackgroundWithTheShadowAndUndoes()
    {
        doc()->edit("test", [](SceneDescription& s) {
            s.objects.showPlane = true;
            s.light.enabled = true;
            s.light.position = glm::vec3(0.3f, 4.0f, 0.3f); // above the sphere: its shadow falls around y = -1
            s.light.castsShadows = true;
            s.camera.pitchDegrees = 30.0f;
            s.environment.background = BackgroundMode::SolidColor;
            s.environment.backgroundColor = kBackground;
        });
        ObjectPanel* panel = window()->objectPanel();
        QCheckBox* box = panel->shadowCatcherBox();
        QVERIFY(box->isEnabled());
        QVERIFY(!box->isChecked());
        const test::HdrFrame before = m_editor.renderHdr(kW, kH);
        box->click();
        QVERIFY(doc()->scene().objects.shadowCatcher);
        const test::HdrFrame after = m_editor.renderHdr(kW, kH);
        // Ground pixels that changed became the background (far from the shadow) or darker than it.
        int background = 0, shadow = 0, brighter = 0;
        for (int y = 0; y < kH; ++y)
            for (int x = 0; x < kW; ++x) {
                const glm::vec3 a = before.at(x, y), b = after.at(x, y);
                if (test::near(a, b, 1e-4f))
                    continue;
                if (test::near(b, kBackground, 2e-3f))
                    ++background;
                else if (test::luminance(b) < test::luminance(kBackground) - 0.05f)
                    ++shadow;
                if (test::luminance(b) > test::luminance(kBackground) + 2e-3f)
                    ++brighter;
            }
        qInfo("catcher on: %d pixels became the background, %d are shadow, %d brighter", background, shadow, brighter);
        QVERIFY(background > 500);
        QVERIFY(shadow > 50);
        QCOMPARE(brighter, 0); // the catcher only darkens the background
        doc()->undoStack()->undo();
        QVERIFY(!doc()->scene().objects.shadowCatcher);
        QVERIFY(!box->isChecked());
        panel->shownBox(SceneObject::Plane)->click(); // hides the plane
        QVERIFY(!doc()->scene().objects.showPlane);
        QVERIFY(!box->isEnabled());
    }
};

// The editor's GL 4.5 core format must be the default before QTEST_MAIN makes the application.
Q_CONSTRUCTOR_FUNCTION(configureSurfaceFormat)
QTEST_MAIN(EditorShadowCatcherTest)
#include "test_editor_shadow_catcher.moc"
