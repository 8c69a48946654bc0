// Two look controls of issue 18. The OCIO config chooser in the Display panel: a config file's
// displays, views and looks fill the combos and the viewport draws through it; the choice is the
// look's (undoable, look modified, material not, saved in the look file, remembered for the next
// session); a broken config is an error naming the file and OCIO's reason while the display keeps
// working exactly as before. And the camera in the undo history: Ctrl+Z after moving the camera
// restores the camera and leaves the material edit before it in place.
#include "core/data_paths.h"
#include "display/ocio_config.h"
#include "editor/document/scene_document.h"
#include "editor/editor_main.h"
#include "editor/main_window.h"
#include "editor/panels/display_panel.h"
#include "editor/panels/ocio_config_chooser.h"
#include "editor/viewport/viewport_widget.h"
#include "scene/look_file.h"
#include "support/editor/editor_fixture.h"
#include "support/test_support.h"

#include <QComboBox>
#include <QLabel>
#include <QSettings>
#include <QTest>
#include <QUndoStack>

using namespace lookbench;
using namespace lookbench::editor;

namespace {
constexpr int kW = 64, kH = 48;

QStringList comboTexts(const QComboBox* box)
{
    QStringList out;
    for (int i = 0; i < box->count(); ++i)
        out << box->itemText(i);
    return out;
}

QStringList names(const std::vector<std::string>& list)
{
    QStringList out;
    for (const std::string& s : list)
        out << QString::fromStdString(s);
    return out;
}

double meanAbsDifference(const QImage& a, const QImage& b)
{
    double sum = 0;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x) {
            const QColor p = a.pixelColor(x, y), q = b.pixelColor(x, y);
            sum += std::abs(p.red() - q.red()) + std::abs(p.green() - q.green()) + std::abs(p.blue() - q.blue());
        }
    return sum / (3.0 * a.width() * a.height());
}
} // namespace

class EditorLookControlsTest : public QObject {
    Q_OBJECT
    test::EditorFixture m_editor;
    QString m_linearConfig; // the shipped config plus a display whose view is the identity
    QImage m_srgbReference; // the built-in sRGB display path, before any config was chosen
    SceneDocument* doc() { return m_editor.document(); }
    DisplayPanel* display() { return m_editor.window()->displayPanel(); }
    OcioConfigChooser* chooser() { return display()->ocioChooser(); }

private slots:
    void initTestCase()
    {
        QVERIFY(m_editor.open());
        QVERIFY(doc()->scene().display.encoding == DisplayEncoding::Srgb);
        m_srgbReference = m_editor.renderDisplay(kW, kH).display;
        std::string text = test::readFileBytes(dataFile("ocio/config.ocio").string());
        const std::string displays = "displays:\n";
        const size_t at = text.find(displays);
        QVERIFY(at != std::string::npos);
        text.insert(at + displays.size(), "  Linear test:\n    - !<View> {name: Scene linear, colorspace: Linear Rec.709 (sRGB)}\n");
        m_linearConfig = m_editor.filePath("linear_test.ocio");
        QVERIFY(test::writeTextFile(m_linearConfig.toStdString(), text));
    }

    void chosenConfigFillsTheCombosAndDrawsTheViewport()
    {
        doc()->edit("Encoding", [](SceneDescription& s) {
            s.display.encoding = DisplayEncoding::Ocio;
            s.display.ocioDisplay = "sRGB";
            s.display.ocioView = "Standard";
        });
        const QImage before = m_editor.renderDisplay(kW, kH).display;
        doc()->markLookSaved({}); // a clean look, to see what the choice dirties
        QVERIFY(!doc()->isModified());

        QVERIFY2(chooser()->chooseFile(m_linearConfig), qPrintable(chooser()->errorText()));
        std::string error;
        const auto expected = OcioConfig::loadFile(m_linearConfig.toStdString(), &error);
        QVERIFY2(expected, error.c_str());
        QCOMPARE(comboTexts(display()->ocioDisplayBox()), names(expected->displays()));
        QVERIFY(comboTexts(display()->ocioDisplayBox()).contains("Linear test"));
        QCOMPARE(comboTexts(display()->ocioViewBox()), names(expected->views(doc()->scene().display.ocioDisplay)));
        QCOMPARE(comboTexts(display()->ocioLookBox()).mid(1), names(expected->looks()));
        QCOMPARE(chooser()->sourceLabel()->text(), QString("linear_test.ocio"));
        QCOMPARE(doc()->ocioConfigPath(), m_linearConfig);
        QVERIFY(doc()->isLookModified());
        QVERIFY(!doc()->isMaterialModified());
        QCOMPARE(doc()->undoStack()->undoText(), QString("OCIO config (look)"));
        QCOMPARE(m_editor.settings()->value("display/ocioConfig").toString(), m_linearConfig);

        // The viewport draws through the chosen config: its identity view shows scene-linear values.
        const int linear = display()->ocioDisplayBox()->findText("Linear test");
        display()->ocioDisplayBox()->setCurrentIndex(linear);
        emit display()->ocioDisplayBox()->activated(linear);
        QCOMPARE(doc()->scene().display.ocioDisplay, std::string("Linear test"));
        const QImage linearImage = m_editor.renderDisplay(kW, kH).display;
        QVERIFY2(meanAbsDifference(before, linearImage) > 5.0, qPrintable(QString::number(meanAbsDifference(before, linearImage))));

        // Saved in the look, and read back.
        QString saveError;
        const QString look = m_editor.filePath("ocio.lookbench");
        QVERIFY2(m_editor.window()->saveLookAs(look, &saveError), qPrintable(saveError));
        const auto loaded = loadLook(look.toStdString(), &error);
        QVERIFY2(loaded, error.c_str());
        QCOMPARE(QString::fromStdString(loaded->ocioConfigPath), m_linearConfig);
        QVERIFY(!doc()->isLookModified());
    }

    void brokenConfigIsAnErrorAndTheDisplayKeepsWorking()
    {
        QCOMPARE(doc()->ocioConfigPath(), m_linearConfig); // from the test above
        const QImage before = m_editor.renderDisplay(kW, kH).display;
        const QStringList displays = comboTexts(display()->ocioDisplayBox());
        const int steps = doc()->undoStack()->count();
        const QString broken = m_editor.filePath("broken.ocio");
        QVERIFY(test::writeTextFile(broken.toStdString(), "ocio_profile_version: 2\ndisplays: [oops\n"));
        QVERIFY(!chooser()->chooseFile(broken));
        const QString error = chooser()->errorText();
        QVERIFY2(error.contains("broken.ocio") && error.size() > broken.size() + 10, qPrintable(error));
        QVERIFY(chooser()->findChild<QLabel*>("ocioConfigError")->isVisibleTo(chooser()));
        // Nothing changed: the document, the lists, the image.
        QCOMPARE(doc()->ocioConfigPath(), m_linearConfig);
        QCOMPARE(doc()->undoStack()->count(), steps);
        QVERIFY(!doc()->isLookModified());
        QCOMPARE(comboTexts(display()->ocioDisplayBox()), displays);
        QCOMPARE(m_editor.renderDisplay(kW, kH).display, before);

        // Back to the default ($OCIO or the shipped config): the built-in display path still works.
        chooser()->useDefault();
        QVERIFY(doc()->ocioConfigPath().isEmpty());
        QVERIFY(chooser()->errorText().isEmpty());
        QVERIFY(!comboTexts(display()->ocioDisplayBox()).contains("Linear test"));
        // The display and view move to ones the default config has.
        QVERIFY(display()->ocioDisplayBox()->findData(QString::fromStdString(doc()->scene().display.ocioDisplay)) >= 0);
        doc()->edit("Encoding", [](SceneDescription& s) { s.display.encoding = DisplayEncoding::Srgb; });
        QCOMPARE(m_editor.renderDisplay(kW, kH).display, m_srgbReference);
        // Undo brings the chosen config back, redo takes it away again.
        doc()->undoStack()->undo();
        doc()->undoStack()->undo();
        QCOMPARE(doc()->ocioConfigPath(), m_linearConfig);
        QVERIFY(comboTexts(display()->ocioDisplayBox()).contains("Linear test"));
        m_editor.undoAll();
        QVERIFY(doc()->ocioConfigPath().isEmpty());
    }

    void ctrlZAfterMovingTheCameraUndoesTheMoveOnly()
    {
        ViewportWidget* view = m_editor.viewport();
        doc()->edit("Roughness", [](SceneDescription& s) { s.material.roughness = 0.23f; });
        const Camera start = doc()->scene().camera;
        doc()->markLookSaved({}); // a clean look: the camera must leave it clean
        // An orbit drag: press, three moves, release.
        const QPoint c = view->rect().center();
        QTest::mousePress(view, Qt::LeftButton, Qt::NoModifier, c);
        for (int i = 1; i <= 3; ++i) {
            const QPointF p(c + QPoint(15 * i, 5 * i));
            QMouseEvent move(QEvent::MouseMove, p, view->mapToGlobal(p), Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
            QApplication::sendEvent(view, &move);
        }
        QTest::mouseRelease(view, Qt::LeftButton, Qt::NoModifier, c + QPoint(45, 15));
        const Camera orbited = doc()->scene().camera;
        QVERIFY(!(orbited == start));
        QCOMPARE(doc()->undoStack()->undoText(), QString("Orbit camera (look)"));
        QVERIFY(!doc()->isLookModified()); // navigation: undoable, but never asks to be saved

        // A burst of wheel notches is one more entry.
        for (int i = 0; i < 3; ++i) {
            QWheelEvent wheel(QPointF(c), view->mapToGlobal(QPointF(c)), QPoint(), QPoint(0, 120), Qt::NoButton,
                              Qt::NoModifier, Qt::NoScrollPhase, false);
            QApplication::sendEvent(view, &wheel);
        }
        QVERIFY(std::abs(doc()->scene().camera.distance - orbited.distance / (1.1f * 1.1f * 1.1f)) < 1e-4f);
        QCOMPARE(doc()->undoStack()->undoText(), QString("Zoom camera (look)"));

        // Ctrl+Z as the artist presses it: the zoom, then the orbit; the material edit stays.
        m_editor.window()->activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(m_editor.window()));
        view->setFocus();
        QTest::keyClick(view, Qt::Key_Z, Qt::ControlModifier);
        QVERIFY(doc()->scene().camera == orbited);
        QCOMPARE(doc()->scene().material.roughness, 0.23f);
        QTest::keyClick(view, Qt::Key_Z, Qt::ControlModifier);
        QVERIFY(doc()->scene().camera == start);
        QCOMPARE(doc()->scene().material.roughness, 0.23f);
        // The next Ctrl+Z is the material edit, and it leaves the camera where it is.
        QTest::keyClick(view, Qt::Key_Z, Qt::ControlModifier);
        QVERIFY(doc()->scene().material.roughness != 0.23f);
        QVERIFY(doc()->scene().camera == start);
        // Redo walks forward again: material, orbit.
        doc()->undoStack()->redo();
        doc()->undoStack()->redo();
        QCOMPARE(doc()->scene().material.roughness, 0.23f);
        QVERIFY(doc()->scene().camera == orbited);
        // A click without a drag records nothing.
        const int steps = doc()->undoStack()->index();
        QTest::mouseClick(view, Qt::LeftButton, Qt::NoModifier, c);
        QCOMPARE(doc()->undoStack()->index(), steps);
    }

    void chosenConfigIsRememberedForTheNextSession()
    {
        QVERIFY2(chooser()->chooseFile(m_linearConfig), qPrintable(chooser()->errorText()));
        m_editor.closeWindow();
        QVERIFY(m_editor.show()); // the same settings, as when the editor is opened again
        QCOMPARE(doc()->ocioConfigPath(), m_linearConfig);
        QVERIFY(!doc()->isLookModified()); // restored, not edited
        QCOMPARE(chooser()->sourceLabel()->text(), QString("linear_test.ocio"));
        QVERIFY(comboTexts(display()->ocioDisplayBox()).contains("Linear test"));
        // Back to the default is remembered too.
        chooser()->useDefault();
        m_editor.closeWindow();
        QVERIFY(m_editor.show());
        QVERIFY(doc()->ocioConfigPath().isEmpty());
        QVERIFY(!comboTexts(display()->ocioDisplayBox()).contains("Linear test"));
    }
};

// The editor's GL 4.5 core format must be the default before QTEST_MAIN makes the application.
Q_CONSTRUCTOR_FUNCTION(configureSurfaceFormat)
QTEST_MAIN(EditorLookControlsTest)
#include "test_editor_look_controls.moc"
