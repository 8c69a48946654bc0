// The Light panel's shadow controls (issue 22) end to end: "Cast shadows" darkens the ground under the
// sphere in the viewport's frame and undoes; "Size" and "Contact" reach the document.
#include "editor/document/scene_document.h"
#include "editor/editor_main.h"
#include "editor/main_window.h"
#include "editor/panels/light_panel.h"
#include "editor/widgets/float_control.h"
#include "support/editor/editor_fixture.h"
#include "support/test_support.h"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QTest>

using namespace lookbench;
using namespace lookbench::editor;

namespace {
constexpr int kW = 160, kH = 120;
}

class EditorShadowsTest : public QObject {
    Q_OBJECT
    test::EditorFixture m_editor;

    MainWindow* window() { return m_editor.window(); }
    SceneDocument* doc() { return m_editor.document(); }

private slots:
    void initTestCase() { QVERIFY(m_editor.open()); }

    void castShadowsDarkensTheGroundAndUndoes()
    {
        doc()->edit("test", [](SceneDescription& s) {
            s.objects.showPlane = true;
            s.light.enabled = true;
            s.light.position = glm::vec3(0.3f, 4.0f, 0.3f); // above the sphere: its shadow falls around y = -1
            s.camera.pitchDegrees = 30.0f;
        });
        const test::HdrFrame before = m_editor.renderHdr(kW, kH);
        LightPanel* panel = window()->lightPanel();
        QVERIFY(!panel->shadowsBox()->isChecked());
        panel->shadowsBox()->click();
        QVERIFY(doc()->scene().light.castsShadows);
        const test::HdrFrame after = m_editor.renderHdr(kW, kH);
        int darker = 0, brighter = 0;
        for (int y = 0; y < kH; ++y)
            for (int x = 0; x < kW; ++x) {
                const float a = test::luminance(before.at(x, y)), b = test::luminance(after.at(x, y));
                darker += b < a - 0.02f;
                brighter += b > a + 1e-3f;
            }
        QVERIFY2(darker > 50, qPrintable(QString::number(darker))); // the shadow on the ground
        QCOMPARE(brighter, 0);                                       // a shadow only takes light away
        doc()->undoStack()->undo();
        QVERIFY(!doc()->scene().light.castsShadows);
        QVERIFY(!panel->shadowsBox()->isChecked());

        panel->lightSize()->spinBox()->setValue(0.25);
        QCOMPARE(doc()->scene().light.size, 0.25f);
        panel->contactOcclusionBox()->click();
        QVERIFY(doc()->scene().options.contactOcclusion);
        doc()->undoStack()->undo();
        QVERIFY(!panel->contactOcclusionBox()->isChecked());
    }
};

// The editor's GL 4.5 core format must be the default before QTEST_MAIN makes the application.
Q_CONSTRUCTOR_FUNCTION(configureSurfaceFormat)
QTEST_MAIN(EditorShadowsTest)
#include "test_editor_shadows.moc"
