// The model's ground occlusion bake in the editor (issue 22, bake thread): with a large generated
// mesh (262k facets, seconds of rays) the viewport keeps presenting frames while the bake runs, the
// status bar shows its progress and its end, the next frame uploads the map, then the idle editor
// draws nothing; destroying the editor while a bake runs returns (the renderer joins its worker).
// (Cancellation by a newer pose is checked in tests/renderer/test_ground_occlusion_thread.cpp, where the
// bake can be held; here a re-bake of a moved model can end between two polls.)
// Measured with events (frames swapped, the renderer's status at each, the bake held at a gate), never
// with timings.
#include "render/scene_renderer.h"

#include "editor/document/scene_document.h"
#include "editor/editor_main.h"
#include "editor/main_window.h"
#include "editor/viewport/background_work_indicator.h"
#include "editor/viewport/viewport_widget.h"
#include "support/editor/editor_fixture.h"
#include "support/test_scenes.h"
#include "support/thread_gate.h"

#include <QTest>

#include <memory>
#include <vector>

using namespace lookbench;
using namespace lookbench::editor;

namespace {
constexpr int kSegments = 512, kRings = 256;

std::shared_ptr<ModelData> largeMesh()
{
    return test::sphereMeshModel(0.5f, glm::vec3(0.0f, 0.8f, 0.0f), kSegments, kRings);
}
} // namespace

class EditorBackgroundBakeTest : public QObject {
    Q_OBJECT
    test::EditorFixture m_editor;

    MainWindow* window() { return m_editor.window(); }
    SceneDocument* doc() { return m_editor.document(); }
    ViewportWidget* viewport() { return m_editor.viewport(); }

private slots:
    void initTestCase()
    {
        QVERIFY(m_editor.open(QSize(640, 480)));
        doc()->edit("test", [](SceneDescription& s) {
            s.objects.showSphere = false;
            s.objects.showPlane = true;
            s.objects.showModel = true;
            s.options.contactOcclusion = true;
        });
    }

    void framesArePresentedWhileTheBakeRuns()
    {
        auto* indicator = window()->findChild<BackgroundWorkIndicator*>();
        QVERIFY(indicator);
        QObject scope; // the connections end with this test, whatever way it ends
        // Per frame the viewport drew (paintGL, not a recomposition of the window for the status
        // bar) and presented: was the bake running then?
        std::vector<bool> framesDuringBake;
        int lastDrawn = viewport()->framesRendered();
        connect(viewport(), &QOpenGLWidget::frameSwapped, &scope, [&] {
            if (viewport()->framesRendered() == lastDrawn)
                return;
            lastDrawn = viewport()->framesRendered();
            framesDuringBake.push_back(viewport()->backgroundWork().running);
        });
        int mostPercent = -1;
        connect(viewport(), &ViewportWidget::backgroundProgress, &scope,
                [&](const QString&, int percent) { mostPercent = std::max(mostPercent, percent); });
        // The worker waits at its first note until the edit's frame is checked: however fast the bake
        // (a few hundred ms here, about two frames), the frame must come while it runs.
        const auto gate = std::make_shared<test::ThreadGate>();
        viewport()->setBackgroundNoteHook([gate] { gate->waitOpen(); });
        viewport()->setModel(largeMesh());
        QTRY_VERIFY_WITH_TIMEOUT(gate->hasBeenReached(), 60000); // the bake began, and is held
        QTRY_VERIFY_WITH_TIMEOUT(!framesDuringBake.empty(), 60000);
        // An edit while it runs: its frame is presented before the bake ends.
        const size_t before = framesDuringBake.size();
        doc()->edit("exposure", [](SceneDescription& s) { s.display.exposureEV += 0.5f; });
        QTRY_VERIFY_WITH_TIMEOUT(framesDuringBake.size() > before, 60000);
        const bool runningAtTheEditsFrame = framesDuringBake[before];
        const bool indicatorShown = !indicator->isHidden();
        gate->release();
        viewport()->setBackgroundNoteHook({});
        QVERIFY2(runningAtTheEditsFrame, "the edit's frame waited for the bake");
        QVERIFY(indicatorShown);
        QTRY_VERIFY_WITH_TIMEOUT(!viewport()->backgroundWork().running, 300000);
        // The frame after the bake uploads the map; the status bar says so and hides its bar.
        QTRY_COMPARE_WITH_TIMEOUT(viewport()->backgroundWork().groundOcclusionUploads, 1, 60000);
        QCOMPARE(viewport()->backgroundWork().groundOcclusionBakes, 1);
        QTRY_COMPARE_WITH_TIMEOUT(indicator->percent(), -1, 10000); // the bar goes, the end stays
        QVERIFY2(indicator->text().contains("baked in"), qPrintable(indicator->text()));
        QVERIFY(!indicator->isHidden()); // the end is on screen, not only in the tooltip
        QVERIFY(mostPercent > 0);
        qInfo("bake of %d facets on the worker: %.0f ms; %zu frames presented during it", 2 * kSegments * (kRings - 1),
              viewport()->backgroundWork().lastGroundOcclusionMs, framesDuringBake.size() - 1);
        // Idle: nothing more is drawn (render on demand).
        const int frames = viewport()->framesRendered();
        QTest::qWait(300);
        QCOMPARE(viewport()->framesRendered(), frames);
    }

    // The window closed while a bake runs (a new model: its BVH is built first, 1-6 s here, against
    // frames of 50-100 ms): the close returns (the renderer's destructor cancels and joins the worker)
    // and no queued note of the worker reaches the destroyed viewport.
    void closingTheEditorDuringABakeIsClean()
    {
        QObject scope;
        bool drawnWhileRunning = false;
        int lastDrawn = viewport()->framesRendered();
        connect(viewport(), &QOpenGLWidget::frameSwapped, &scope, [&] {
            if (viewport()->framesRendered() != lastDrawn)
                drawnWhileRunning = viewport()->backgroundWork().running;
            lastDrawn = viewport()->framesRendered();
        });
        viewport()->setModel(largeMesh());
        QTRY_VERIFY_WITH_TIMEOUT(drawnWhileRunning, 60000);
        QVERIFY(viewport()->backgroundWork().running);
        m_editor.closeWindow();
        QTest::qWait(100); // queued notes of the worker, if any, must find nothing to call
        QVERIFY(!m_editor.window());
    }
};

// The editor's GL 4.5 core format must be the default before QTEST_MAIN makes the application.
Q_CONSTRUCTOR_FUNCTION(configureSurfaceFormat)
QTEST_MAIN(EditorBackgroundBakeTest)
#include "test_editor_background_bake.moc"
