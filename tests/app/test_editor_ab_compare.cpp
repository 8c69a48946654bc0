// The A/B comparison under Xvfb: Snapshot A keeps the material and the environment on screen, the
// document goes on as B, and the viewport shows A left of the divider and B right of it. The frames
// are read back and each side is checked against a plain frame of its own look; moving the divider or
// editing B draws A's scene no more; two HDRIs give each side its own sky.
// The renderer headers bring in libepoxy, which must precede every Qt OpenGL header.
#include "ibl/environment_maps.h"

#include "editor/document/scene_document.h"
#include "editor/editor_main.h"
#include "editor/main_window.h"
#include "editor/panels/environment_panel.h"
#include "editor/viewport/ab_snapshot.h"
#include "editor/viewport/compare_overlay.h"
#include "editor/viewport/viewport_widget.h"
#include "scene/camera.h"
#include "support/editor/editor_fixture.h"
#include "support/test_support.h"

#include <QAction>
#include <QLabel>
#include <QTest>
#include <QUndoStack>

#include <algorithm>

using namespace lookbench;
using namespace lookbench::editor;

namespace {
constexpr int kW = 160, kH = 120;
// The plain frame may take the direct display path and the A/B frame always the display pass: the
// same picture to one 8-bit step (scene_renderer.h), plus one for llvmpipe's float evaluation.
constexpr int kTolerance = 2;

// Largest per-channel difference of two images over columns [x0, x1) and rows [y0, y1).
int maxDifference(const QImage& a, const QImage& b, int x0, int x1, int y0 = 0, int y1 = kH)
{
    int worst = 0;
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) {
            const QRgb p = a.pixel(x, y), q = b.pixel(x, y);
            worst = std::max({worst, std::abs(qRed(p) - qRed(q)), std::abs(qGreen(p) - qGreen(q)),
                              std::abs(qBlue(p) - qBlue(q))});
        }
    return worst;
}

void setBase(SceneDocument* doc, glm::vec3 colour)
{
    doc->edit("base colour", [&](SceneDescription& s) {
        s.material.baseColor = colour;
        s.material.metallic = 0.0f;
        s.material.roughness = 0.4f;
    });
}

constexpr glm::vec3 kRed{0.8f, 0.04f, 0.04f};
constexpr glm::vec3 kBlue{0.04f, 0.04f, 0.8f};
} // namespace

class EditorAbCompareTest : public QObject {
    Q_OBJECT
    test::EditorFixture m_editor;
    MainWindow* window() { return m_editor.window(); }
    SceneDocument* doc() { return m_editor.document(); }
    ViewportWidget* view() { return m_editor.viewport(); }
    AbSnapshot* ab() { return view()->abSnapshot(); }
    QImage render() { return m_editor.renderDisplay(kW, kH).display; }
    // The split's column (the display pass's pane edge: pixel centres left of the divider are A's).
    static int split(float divider) { return int(std::ceil(double(divider) * kW - 0.5)); }

private slots:
    void initTestCase() { QVERIFY(m_editor.open(QSize(1000, 700))); }
    void cleanup()
    {
        ab()->clear();
        m_editor.undoAll();
        QVERIFY(m_editor.waitForEnvironment());
    }

    void snapshotAThenEditingBShowsEachOnItsSide()
    {
        setBase(doc(), kRed);
        const QImage plainA = render();
        QVERIFY(!ab()->swapAction()->isEnabled());
        ab()->snapshotAction()->trigger();
        QVERIFY(ab()->active() && ab()->swapAction()->isEnabled());
        setBase(doc(), kBlue);
        const QImage split2 = render();
        ab()->clear();
        const QImage plainB = render();

        // The sphere's centre row either side of the middle: red on the left, blue on the right.
        const QRgb left = split2.pixel(kW / 2 - 10, kH / 2), right = split2.pixel(kW / 2 + 10, kH / 2);
        qInfo("left %d %d %d, right %d %d %d", qRed(left), qGreen(left), qBlue(left), qRed(right), qGreen(right),
              qBlue(right));
        QVERIFY(qRed(left) > qBlue(left) + 40);
        QVERIFY(qBlue(right) > qRed(right) + 40);
        // Each side is its own look's plain frame, and the two looks differ there (the check can fail).
        const int s = split(0.5f);
        const int errA = maxDifference(split2, plainA, 0, s), errB = maxDifference(split2, plainB, s, kW);
        qInfo("A side vs A's frame: %d code values; B side vs B's frame: %d", errA, errB);
        QVERIFY2(errA <= kTolerance, qPrintable(QString::number(errA)));
        QVERIFY2(errB <= kTolerance, qPrintable(QString::number(errB)));
        QVERIFY(maxDifference(plainA, plainB, 0, s) > 40);
        QVERIFY(maxDifference(plainA, plainB, s, kW) > 40);
    }

    void theSidesAreLabelledAndMovingTheDividerDrawsNoSceneOfA()
    {
        setBase(doc(), kRed);
        ab()->snapshotAction()->trigger();
        setBase(doc(), kBlue);
        QLabel* a = view()->compareOverlay()->label(0);
        QLabel* b = view()->compareOverlay()->label(1);
        QVERIFY(a->isVisible() && b->isVisible());
        QVERIFY2(a->toolTip().startsWith("A ") && a->toolTip().contains("studio"), qPrintable(a->toolTip()));
        QVERIFY2(b->toolTip().startsWith("B "), qPrintable(b->toolTip()));
        QVERIFY(b->geometry().left() >= view()->width() / 2);
        QVERIFY(view()->compareOverlay()->divider()->isVisible());

        render();
        const int drawn = view()->abFramesOfA();
        QVERIFY(drawn >= 1);
        // The divider moves left: the columns between its old and new place show B, and A is not drawn.
        doc()->edit("divider", [](SceneDescription& s) { s.compare.divider = 0.3f; });
        const QImage moved = render();
        QCOMPARE(view()->abFramesOfA(), drawn);
        const QRgb between = moved.pixel(kW / 2 - 10, kH / 2);
        QVERIFY(qBlue(between) > qRed(between) + 40);
        // Editing B, or its exposure, draws no scene of A either.
        doc()->edit("rough", [](SceneDescription& s) { s.material.roughness = 0.2f; });
        doc()->edit("exposure", [](SceneDescription& s) { s.display.exposureEV = 0.5f; });
        render();
        QCOMPARE(view()->abFramesOfA(), drawn);
        // The camera is both sides': an orbit draws A again, once.
        Camera c = doc()->scene().camera;
        orbit(c, 10.0f, 0.0f);
        doc()->setCamera(c);
        render();
        QCOMPARE(view()->abFramesOfA(), drawn + 1);

        ab()->clearAction()->trigger();
        QVERIFY(!a->isVisible() && !view()->compareOverlay()->divider()->isVisible());
    }

    void swapExchangesTheSidesInOneUndoStep()
    {
        setBase(doc(), kRed);
        ab()->snapshotAction()->trigger();
        setBase(doc(), kBlue);
        const int steps = doc()->undoStack()->count();
        ab()->swapAction()->trigger();
        QCOMPARE(doc()->scene().material.baseColor, kRed);
        QVERIFY(ab()->material() && ab()->material()->baseColor == kBlue);
        QCOMPARE(doc()->undoStack()->count(), steps + 1);
        const QImage swapped = render();
        const QRgb left = swapped.pixel(kW / 2 - 10, kH / 2), right = swapped.pixel(kW / 2 + 10, kH / 2);
        QVERIFY(qBlue(left) > qRed(left) + 40);
        QVERIFY(qRed(right) > qBlue(right) + 40);
        doc()->undoStack()->undo();
        QCOMPARE(doc()->scene().material.baseColor, kBlue);
    }

    void exportComparisonWritesTheSplitWithTheSidesLabels()
    {
        setBase(doc(), kRed);
        ab()->snapshotAction()->trigger();
        setBase(doc(), kBlue);
        QCOMPARE(doc()->scene().compare.mode, CompareView::Mode::Off); // A/B alone is enough to export
        const QImage shown = render();
        const QString path = m_editor.filePath("ab.png");
        QString error;
        QVERIFY2(window()->exportComparison(path, kW, kH, &error), qPrintable(error));
        const test::ImageFile<std::uint8_t> file = test::readImageBytes(path.toStdString());
        QCOMPARE(file.width, kW);
        QCOMPARE(file.height, kH);
        const int l = kW / 2 - 10, r = kW / 2 + 10, y = kH / 2;
        QVERIFY(file.at(l, y, 0) > file.at(l, y, 2) + 40); // A red on the left
        QVERIFY(file.at(r, y, 2) > file.at(r, y, 0) + 40); // B blue on the right
        // A label box darkens each side's top-left corner.
        for (const int x : {6, split(0.5f) + 6}) {
            const QRgb plain = shown.pixel(x, 6);
            QVERIFY2(file.at(x, 6, 0) + file.at(x, 6, 1) + file.at(x, 6, 2) + 30 < qRed(plain) + qGreen(plain) + qBlue(plain),
                     qPrintable(QString::number(x)));
        }
    }

    void aSnapshotTakenWhileItsHdriBakesGetsThatHdriOnceBaked()
    {
        QString sunset;
        for (const QString& path : builtInHdris())
            if (path.endsWith("sunset.exr"))
                sunset = path;
        window()->openHdri(sunset);
        ab()->snapshotAction()->trigger(); // sunset is still loading: studio's maps are on screen
        QVERIFY(ab()->maps() && ab()->maps()->sourceName == "studio.exr");
        QVERIFY(m_editor.waitForEnvironment());
        QTRY_VERIFY(ab()->maps() && ab()->maps()->sourceName == "sunset.exr");
        // B goes back to studio: A keeps sunset.
        doc()->undoStack()->undo();
        QVERIFY(m_editor.waitForEnvironment());
        QCOMPARE(ab()->maps()->sourceName, std::string("sunset.exr"));
    }

    void twoHdrisGiveEachSideItsOwnSky()
    {
        const QImage studio = render();
        ab()->snapshotAction()->trigger();
        QString sunset;
        for (const QString& path : builtInHdris())
            if (path.endsWith("sunset.exr"))
                sunset = path;
        QVERIFY(!sunset.isEmpty());
        window()->openHdri(sunset);
        QVERIFY(m_editor.waitForEnvironment());
        QTRY_VERIFY(view()->compareOverlay()->label(1)->toolTip().contains("sunset"));
        QVERIFY(view()->compareOverlay()->label(0)->toolTip().contains("studio"));
        const QImage both = render();
        ab()->clear();
        const QImage sunsetOnly = render();
        // The sky above the sphere (the top rows): studio's on the left, sunset's on the right.
        const int s = split(0.5f), rows = kH / 5;
        const int errA = maxDifference(both, studio, 0, s, 0, rows), errB = maxDifference(both, sunsetOnly, s, kW, 0, rows);
        const int apart = std::min(maxDifference(studio, sunsetOnly, 0, s, 0, rows),
                                   maxDifference(studio, sunsetOnly, s, kW, 0, rows));
        qInfo("sky: A side vs studio %d, B side vs sunset %d code values; studio and sunset differ by %d", errA, errB,
              apart);
        QVERIFY2(errA <= kTolerance, qPrintable(QString::number(errA)));
        QVERIFY2(errB <= kTolerance, qPrintable(QString::number(errB)));
        QVERIFY(apart > 20);
    }
};

// The editor's GL 4.5 core format must be the default before QTEST_MAIN makes the application.
Q_CONSTRUCTOR_FUNCTION(configureSurfaceFormat)
QTEST_MAIN(EditorAbCompareTest)
#include "test_editor_ab_compare.moc"
