// The viewport's tools end to end under Xvfb, driven by mouse events on the real widgets: the pixel
// probe reports the value the frame holds at that pixel, Shift+right drag rotates the environment in
// one undo step, auto-rotate orbits only while on, slow frames are reduced only during interaction
// (then one full frame, then idle), the false-colour view shows its legend, and the tiled export
// writes a 4096 x 4096 PNG (and a cancelled one writes nothing).
// The renderer headers bring in libepoxy, which must precede every Qt OpenGL header.
#include "render/interactive_resolution.h"
#include "render/tiled_export.h"

#include "editor/document/scene_document.h"
#include "editor/editor_main.h"
#include "editor/main_window.h"
#include "editor/panels/environment_panel.h"
#include "editor/viewport/false_colour_legend.h"
#include "editor/viewport/pixel_probe.h"
#include "editor/viewport/viewport_widget.h"
#include "image/hdr_image.h"
#include "support/editor/editor_fixture.h"
#include "support/test_support.h"

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QMouseEvent>
#include <QTest>
#include <QUndoStack>

#include <cmath>

using namespace lookbench;
using namespace lookbench::editor;

namespace {
void sendMove(QWidget* w, QPointF p, Qt::MouseButtons buttons, Qt::KeyboardModifiers modifiers)
{
    QMouseEvent move(QEvent::MouseMove, p, w->mapToGlobal(p), Qt::NoButton, buttons, modifiers);
    QApplication::sendEvent(w, &move);
}
} // namespace

class EditorViewportToolsTest : public QObject {
    Q_OBJECT
    test::EditorFixture m_editor;

    SceneDocument* doc() { return m_editor.document(); }
    ViewportWidget* view() { return m_editor.viewport(); }
    // Waits until the viewport has drawn a frame after now.
    bool waitForFrame()
    {
        const int before = view()->framesRendered();
        view()->update();
        return QTest::qWaitFor([&] { return view()->framesRendered() > before; }, 10000);
    }

private slots:
    void initTestCase() { QVERIFY(m_editor.open(QSize(900, 640))); }
    void cleanup()
    {
        view()->autoRotateAction()->setChecked(false);
        view()->interactiveResolution().setBudgetMs(render::InteractiveResolution::kDefaultBudgetMs);
        m_editor.undoAll();
    }

    void probeReportsTheValueAtThePixel()
    {
        // A constant sky: every sky pixel holds the same known radiance.
        const glm::vec3 sky(0.5f, 0.25f, 0.125f);
        QCOMPARE(view()->bakeEnvironment(makeHdrImage(64, 32, [&](int, int) { return sky; }), "constant"),
                 std::string());
        doc()->edit("test", [](SceneDescription& s) {
            s.environment.background = BackgroundMode::Environment;
            s.environment.intensity = 1.0f;
            s.environment.exposureEV = 0.0f;
            s.environment.rotationDegrees = 0.0f;
        });
        QVERIFY(waitForFrame());
        const QPoint corner(12, 10); // far from the sphere and the plane: sky
        QTest::mouseMove(view(), corner);
        sendMove(view(), corner, Qt::NoButton, Qt::NoModifier);
        QVERIFY(QTest::qWaitFor([&] { return view()->probeOverlay()->isVisible(); }, 3000));
        const ProbeReading r = view()->probeAt(corner);
        // What the frame holds at that pixel, read back whole by the fixture.
        const test::HdrFrame frame = m_editor.lastHdrFrame();
        const qreal dpr = view()->devicePixelRatioF();
        const glm::vec3 held = frame.at(int(corner.x() * dpr), int(corner.y() * dpr));
        QVERIFY2(test::near(r.sceneLinear, held, 1e-6f), test::str(r.sceneLinear) + " vs " + test::str(held));
        // And that is the sky's radiance (the bake's cube of a constant image, half floats: 1e-3).
        QVERIFY2(test::nearScaled(r.sceneLinear, sky, 2e-3f), test::str(r.sceneLinear));
        QVERIFY(std::abs(r.luminance - test::luminance(sky)) < 1e-3f);
        const float ev = std::log2(test::luminance(sky) * std::exp2(doc()->scene().display.exposureEV) / 0.18f);
        QVERIFY(std::abs(r.ev - ev) < 0.01f);
        const QString text = view()->probeOverlay()->text();
        QVERIFY2(text.contains("linear 0.500") && text.contains("0.250") && text.contains("EV"), qPrintable(text));
        QVERIFY2(text.contains("display"), qPrintable(text));
        // Leaving the viewport hides it.
        QEvent leave(QEvent::Leave);
        QApplication::sendEvent(view(), &leave);
        QVERIFY(!view()->probeOverlay()->isVisible());
    }

    void falseColourViewShowsItsLegend()
    {
        QVERIFY(!view()->falseColourLegend()->isVisible());
        doc()->edit("test", [](SceneDescription& s) { s.display.view = DisplayView::FalseColour; });
        QVERIFY(view()->falseColourLegend()->isVisible());
        doc()->edit("test", [](SceneDescription& s) { s.display.view = DisplayView::Image; });
        QVERIFY(!view()->falseColourLegend()->isVisible());
    }

    void shiftRightDragRotatesTheEnvironment()
    {
        view()->setFocus();
        const float before = doc()->scene().environment.rotationDegrees;
        const Camera camera = doc()->scene().camera;
        const int steps = doc()->undoStack()->index(); // earlier tests leave undone steps above it
        const QPoint c = view()->rect().center();
        QTest::mousePress(view(), Qt::RightButton, Qt::ShiftModifier, c);
        for (int i = 1; i <= 4; ++i)
            sendMove(view(), c + QPoint(10 * i, 0), Qt::RightButton, Qt::ShiftModifier);
        QTest::mouseRelease(view(), Qt::RightButton, Qt::ShiftModifier, c + QPoint(40, 0));
        // 40 px at half a degree per pixel; the camera did not zoom.
        QVERIFY2(std::abs(doc()->scene().environment.rotationDegrees - (before + 20.0f)) < 1e-3f,
                 qPrintable(QString::number(doc()->scene().environment.rotationDegrees)));
        QVERIFY(doc()->scene().camera == camera);
        QCOMPARE(doc()->undoStack()->index(), steps + 1); // one drag, one undo step
        doc()->undoStack()->undo();
        QCOMPARE(doc()->scene().environment.rotationDegrees, before);
        // A plain right drag still zooms.
        QTest::mousePress(view(), Qt::RightButton, Qt::NoModifier, c);
        sendMove(view(), c + QPoint(0, 40), Qt::RightButton, Qt::NoModifier);
        QTest::mouseRelease(view(), Qt::RightButton, Qt::NoModifier, c + QPoint(0, 40));
        QCOMPARE(doc()->scene().environment.rotationDegrees, before);
        QVERIFY(doc()->scene().camera.distance != camera.distance);
    }

    void autoRotateOrbitsOnlyWhileOn()
    {
        const float yaw = doc()->scene().camera.yawDegrees;
        view()->autoRotateAction()->setChecked(true);
        QTest::qWait(400);
        const float turned = doc()->scene().camera.yawDegrees;
        // 20 degrees a second for ~0.4 s.
        QVERIFY2(std::abs(turned - yaw) > 2.0f, qPrintable(QString::number(turned - yaw)));
        view()->autoRotateAction()->setChecked(false);
        // The interaction the ticks made ends; its one full frame follows if the last was reduced.
        const int full = view()->fullFrames();
        QVERIFY(QTest::qWaitFor([&] { return !view()->interacting(); }, 10000));
        if (view()->lastFrameScale() < 1.0)
            QVERIFY(QTest::qWaitFor([&] { return view()->fullFrames() > full; }, 10000));
        QTest::qWait(100);
        const float stopped = doc()->scene().camera.yawDegrees;
        const int frames = view()->framesRendered();
        QTest::qWait(400);
        QCOMPARE(doc()->scene().camera.yawDegrees, stopped);
        QCOMPARE(view()->framesRendered(), frames); // off and idle: no frame at all
    }

    void reducedFramesOnlyDuringInteraction()
    {
        QVERIFY(waitForFrame());
        QTest::qWait(render::InteractiveResolution::kSettleMs + 100);
        // Every frame is "slow" against a budget of a microsecond.
        view()->interactiveResolution().setBudgetMs(0.001);
        const int reducedBefore = view()->reducedFrames();
        const QPoint c = view()->rect().center();
        QTest::mousePress(view(), Qt::LeftButton, Qt::NoModifier, c);
        for (int i = 1; i <= 6; ++i) {
            sendMove(view(), c + QPoint(8 * i, 0), Qt::LeftButton, Qt::NoModifier);
            QVERIFY(waitForFrame());
            // The first move starts the interaction (a lone change is drawn whole); the next ones
            // continue it.
            QCOMPARE(view()->interacting(), i > 1);
            QCOMPARE(view()->lastFrameScale(), i > 1 ? render::InteractiveResolution::kMinScale : 1.0);
        }
        QTest::mouseRelease(view(), Qt::LeftButton, Qt::NoModifier, c + QPoint(48, 0));
        QCOMPARE(view()->reducedFrames(), reducedBefore + 5);
        // Input stopped: one full frame follows, then nothing.
        const int fullBefore = view()->fullFrames();
        QVERIFY(QTest::qWaitFor([&] { return view()->fullFrames() > fullBefore; }, 3000));
        QCOMPARE(view()->lastFrameScale(), 1.0);
        const int frames = view()->framesRendered();
        QTest::qWait(500);
        QCOMPARE(view()->framesRendered(), frames);
        QCOMPARE(view()->fullFrames(), fullBefore + 1);
        QVERIFY(!view()->interacting());
        // A lone edit is drawn whole even when frames are slow.
        const int reduced = view()->reducedFrames();
        doc()->edit("test", [](SceneDescription& s) { s.material.roughness = 0.61f; });
        QVERIFY(waitForFrame());
        QCOMPARE(view()->reducedFrames(), reduced);
        // With a budget every frame fits, a drag draws no reduced frame at all.
        view()->interactiveResolution().setBudgetMs(1e9);
        QTest::mousePress(view(), Qt::LeftButton, Qt::NoModifier, c);
        for (int i = 1; i <= 3; ++i) {
            sendMove(view(), c + QPoint(8 * i, 0), Qt::LeftButton, Qt::NoModifier);
            QVERIFY(waitForFrame());
        }
        QTest::mouseRelease(view(), Qt::LeftButton, Qt::NoModifier, c + QPoint(24, 0));
        QCOMPARE(view()->reducedFrames(), reduced);
    }

    // The sampled specular lobe (Environment panel): the frame drawn when input stops samples, the
    // full-size frames drawn during a drag keep the split sum's lookup (the reduced ones draw the scene
    // the same way, through renderReducedFrame).
    void sampledSpecularWaitsForTheDragToEnd()
    {
        QCheckBox* box = m_editor.window()->environmentPanel()->sampledSpecularBox();
        QVERIFY(!box->isChecked() && !doc()->scene().options.sampledSpecular);
        QVERIFY(QTest::qWaitFor([&] { return !view()->interacting(); }, 3000)); // the last test's drag settled
        QVERIFY(waitForFrame());
        QVERIFY(!view()->lastFrameSampledSpecular());
        box->click();
        QVERIFY(doc()->scene().options.sampledSpecular);
        QVERIFY(waitForFrame());
        QVERIFY(view()->lastFrameSampledSpecular());
        QTest::qWait(render::InteractiveResolution::kSettleMs + 100);
        view()->interactiveResolution().setBudgetMs(1e9); // full-size frames during the drag too
        const QPoint c = view()->rect().center();
        QTest::mousePress(view(), Qt::LeftButton, Qt::NoModifier, c);
        int fastFrames = 0;
        for (int i = 1; i <= 3; ++i) {
            sendMove(view(), c + QPoint(8 * i, 0), Qt::LeftButton, Qt::NoModifier);
            QVERIFY(waitForFrame());
            QCOMPARE(view()->lastFrameSampledSpecular(), !view()->lastFrameDuringInteraction());
            fastFrames += view()->lastFrameDuringInteraction() ? 1 : 0;
        }
        QVERIFY(fastFrames > 0);
        QTest::mouseRelease(view(), Qt::LeftButton, Qt::NoModifier, c + QPoint(24, 0));
        QVERIFY(QTest::qWaitFor([&] { return !view()->interacting() && view()->lastFrameSampledSpecular(); }, 3000));
        box->click();
        QVERIFY(!doc()->scene().options.sampledSpecular);
        QVERIFY(waitForFrame());
        QVERIFY(!view()->lastFrameSampledSpecular());
    }

    void exports4096SquarePngInTiles()
    {
        doc()->edit("test", [](SceneDescription& s) { s.options.msaaSamples = 1; }); // keeps the test fast
        const QString path = m_editor.filePath("big.png");
        render::ExportSettings settings;
        settings.width = settings.height = 4096;
        int calls = 0, total = 0;
        const QString error = view()->exportTiledPng(path, settings, [&](int, int n) {
            ++calls;
            total = n;
            QApplication::processEvents();
            return true;
        });
        QVERIFY2(error.isEmpty(), qPrintable(error));
        QCOMPARE(total, 16);
        QCOMPARE(calls, 17); // before the first tile and after each
        const auto file = test::readImageBytes(path.toStdString());
        QCOMPARE(file.width, 4096);
        QCOMPARE(file.height, 4096);

        // Cancelled after the first tile: nothing written.
        const QString cancelled = m_editor.filePath("cancelled.png");
        const QString why = view()->exportTiledPng(cancelled, settings, [](int done, int) { return done < 1; });
        QCOMPARE(why, QString("cancelled"));
        QVERIFY(!QFileInfo::exists(cancelled));
        // A bad size is refused with the file named.
        settings.width = 9000;
        QVERIFY(view()->exportTiledPng(path, settings, [](int, int) { return true; }).contains("outside 1..8192"));
    }
};

// The editor's GL 4.5 core format must be the default before QTEST_MAIN makes the application.
Q_CONSTRUCTOR_FUNCTION(configureSurfaceFormat)
QTEST_MAIN(EditorViewportToolsTest)
#include "test_editor_viewport_tools.moc"
