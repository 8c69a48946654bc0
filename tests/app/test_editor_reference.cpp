// The editor's reference mode under Xvfb: the View toggles switch the viewport to the Monte Carlo
// reference, frames keep coming while the accumulation grows and stop at the cap (render on demand
// again), a Material slider restarts it, the difference view shows its heat scale with numbers, and
// turning it off returns to the real-time frame.
#include "editor/document/scene_document.h"
#include "editor/main_window.h"
#include "editor/panels/material_panel.h"
#include "editor/viewport/reference_overlay.h"
#include "editor/viewport/reference_view.h"
#include "editor/viewport/viewport_widget.h"
#include "editor/widgets/float_control.h"
#include "support/editor/editor_fixture.h"

#include <QAction>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QMenuBar>
#include <QTest>

using namespace lookbench;
using namespace lookbench::editor;

namespace {
constexpr int kSamplesPerFrame = 4;
constexpr int kCap = 24;
} // namespace

class EditorReferenceTest : public QObject {
    Q_OBJECT
    test::EditorFixture m_editor;

    MainWindow* window() { return m_editor.window(); }
    ViewportWidget* view() { return m_editor.viewport(); }
    ReferenceViewController* reference() { return view()->reference(); }

private slots:
    void initTestCase()
    {
        QVERIFY(m_editor.open(QSize(900, 640))); // keeps a llvmpipe reference frame at a fraction of a second
        ReferenceSettings s;
        s.samplesPerFrame = kSamplesPerFrame;
        s.maxSamplesPerPixel = kCap;
        reference()->setSettings(s);
    }

    void togglesAreInTheViewMenu()
    {
        QStringList texts;
        for (QAction* menu : window()->menuBar()->actions())
            if (menu->menu() && menu->text().contains("View"))
                for (QAction* a : menu->menu()->actions())
                    texts << a->text();
        QVERIFY2(texts.contains(reference()->referenceAction()->text()), qPrintable(texts.join(", ")));
        QVERIFY(texts.contains(reference()->differenceAction()->text()));
        QCOMPARE(reference()->referenceAction()->shortcut(), QKeySequence(Qt::Key_R));
    }

    void accumulatesUpToTheCapThenIdles()
    {
        QVERIFY(!reference()->active());
        reference()->referenceAction()->trigger();
        QCOMPARE(reference()->mode(), ReferenceMode::Reference);
        // Samples grow frame by frame (each frame adds kSamplesPerFrame) ...
        QTRY_VERIFY_WITH_TIMEOUT(reference()->stats().samplesPerPixel >= 2 * kSamplesPerFrame, 60000);
        QVERIFY(reference()->stats().samplesPerPixel % kSamplesPerFrame == 0);
        // ... until the cap, where they stop.
        QTRY_VERIFY_WITH_TIMEOUT(reference()->stats().converged, 120000);
        QCOMPARE(reference()->stats().samplesPerPixel, kCap);
        QCOMPARE(reference()->stats().frames, kCap / kSamplesPerFrame);
        const ReferenceStats s = reference()->stats();
        qInfo("reference at the cap: %d spp in %d frames, last %.1f ms, total %.1f ms, RMS %.5f (%.2f %% luminance)",
              s.samplesPerPixel, s.frames, s.lastFrameMs, s.totalMs, s.rmsDifference, 100.0 * s.rmsRelativeDifference);
        QVERIFY(s.totalMs > 0.0 && s.rmsDifference > 0.0);
        // Render on demand again: no more frames arrive while nothing changes.
        QTest::qWait(100); // let the frame that found the cap finish
        const int frames = view()->framesRendered();
        QTest::qWait(600);
        QCOMPARE(view()->framesRendered(), frames);
        QCOMPARE(reference()->stats().samplesPerPixel, kCap);
        // The live line says what the stats say.
        const QLabel* label = reference()->overlay()->statsLabel();
        QVERIFY(label->isVisible());
        QVERIFY2(label->text().contains(QString("%1 / %2 spp").arg(kCap).arg(kCap)), qPrintable(label->text()));
    }

    // The editor splits a pass into bands of rows within a frame budget; the line says how far the
    // pass under way is.
    void statsLineShowsThePassUnderWay()
    {
        ReferenceSettings settings;
        settings.maxSamplesPerPixel = 64;
        ReferenceStats stats;
        stats.samplesPerPixel = 16;
        stats.passProgress = 0.375;
        const QString line = referenceStatsText(stats, settings);
        QVERIFY2(line.contains("16 / 64 spp (next pass 37 %)"), qPrintable(line));
        stats.passProgress = 0.0;
        QVERIFY(!referenceStatsText(stats, settings).contains("next pass"));
        stats.samplesPerPixel = 0; // the first pass: no RMS yet
        stats.passProgress = 0.5;
        const QString first = referenceStatsText(stats, settings);
        QVERIFY2(first.contains("first pass 50 %") && !first.contains("RMS"), qPrintable(first));
        QVERIFY(reference()->settings().frameBudgetMs == 0.0); // what the panel set ...
        QVERIFY(reference()->effectiveSettings().frameBudgetMs > 0.0); // ... and what the renderer gets
    }

    void sliderChangeRestartsTheAccumulation()
    {
        QVERIFY(reference()->stats().converged);
        int lowest = reference()->stats().samplesPerPixel;
        const auto c = connect(reference(), &ReferenceViewController::statsChanged, this,
                               [&](const ReferenceStats& s) { lowest = std::min(lowest, s.samplesPerPixel); });
        window()->materialPanel()->roughness()->spinBox()->setValue(0.2);
        QCOMPARE(window()->document()->scene().material.roughness, 0.2f);
        // Restarted: back to no samples, or one pass's where a pass fits in one frame's budget.
        QTRY_VERIFY_WITH_TIMEOUT(lowest <= kSamplesPerFrame, 60000);
        QTRY_VERIFY_WITH_TIMEOUT(reference()->stats().converged, 120000); // and accumulates to the cap again
        QCOMPARE(reference()->stats().samplesPerPixel, kCap);
        disconnect(c);
    }

    void differenceViewShowsTheHeatScale()
    {
        reference()->differenceAction()->trigger();
        QCOMPARE(reference()->mode(), ReferenceMode::Difference);
        QVERIFY(!reference()->referenceAction()->isChecked());
        // Switching the view keeps the mean (it is the same accumulation), and shows the scale.
        QTRY_VERIFY(reference()->overlay()->scaleBar()->isVisible());
        QCOMPARE(reference()->stats().samplesPerPixel, kCap);
        QCOMPARE(reference()->overlay()->scaleBar()->tickLabels(),
                 QStringList({"-25 %", "-12.5 %", "0", "+12.5 %", "+25 %"}));
        // Sky pixels have no object coverage: the flat grey 0.12 (code value 31) of the view.
        const QImage shown = view()->grabFramebuffer();
        const QColor corner = shown.pixelColor(4, 4);
        QVERIFY2(std::abs(corner.red() - 31) <= 1 && corner.red() == corner.green() && corner.green() == corner.blue(),
                 qPrintable(corner.name()));
    }

    void turningItOffReturnsToRealTime()
    {
        reference()->differenceAction()->trigger(); // unchecks: off
        QCOMPARE(reference()->mode(), ReferenceMode::Off);
        QTRY_VERIFY(!reference()->overlay()->statsLabel()->isVisible());
        QVERIFY(!reference()->overlay()->scaleBar()->isVisible());
        const QImage shown = view()->grabFramebuffer();
        const QColor corner = shown.pixelColor(4, 4);
        QVERIFY2(corner != QColor(31, 31, 31), qPrintable(corner.name())); // the studio HDRI again
    }

    void cleanupTestCase() { m_editor.closeWindow(); }
};

QTEST_MAIN(EditorReferenceTest)
#include "test_editor_reference.moc"
