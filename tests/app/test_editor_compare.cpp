// The editor's side-by-side comparison under Xvfb: the Display panel's Compare section and the
// viewport's wipe divider drive SceneDescription::compare; the display image the viewport renders is
// read back and each pane is checked against the CPU reference of its own settings
// (tonemap::displayPixel) applied to the same frame's scene-linear pixels.
#include "editor/document/scene_document.h"
#include "editor/editor_main.h"
#include "editor/main_window.h"
#include "editor/panels/display_panel.h"
#include "editor/viewport/compare_overlay.h"
#include "editor/viewport/viewport_widget.h"
#include "editor/widgets/float_control.h"
#include "math/tonemap.h"
#include "support/editor/editor_fixture.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QTest>

#include <cmath>

using namespace lookbench;
using namespace lookbench::editor;

namespace {
constexpr int kW = 160, kH = 120;
// The display pass runs in float on RGBA16F input and the target stores 8 bits: 0.5 code value of
// quantisation plus llvmpipe's float evaluation of pow/exp in the sRGB curve stays inside 1.5.
constexpr float kTolerance = 1.5f;

// The display pass's pane edge rounding (pixel centres inside the pane), for the expected boundaries.
int edge(float fraction, int size)
{
    return std::clamp(int(std::ceil(double(fraction) * size - 0.5)), 0, size);
}

// The display image (RGB888) and the same frame's scene-linear pixels, both rows from the top.
struct Displayed : test::EditorFrame {
    glm::vec3 code(int x, int y) const
    {
        const QRgb p = display.pixel(x, y);
        return {float(qRed(p)), float(qGreen(p)), float(qBlue(p))};
    }
    glm::vec3 expected(int x, int y, const DisplaySettings& s) const
    {
        return tonemap::displayPixel(hdr.at(x, y), s) * 255.0f;
    }
};

// Largest difference (code values) between the image and `s`'s reference over a rectangle,
// skipping pixels inside `skip`.
float maxError(const Displayed& d, const QRect& r, const DisplaySettings& s, const std::vector<QRect>& skip = {})
{
    float worst = 0.0f;
    for (int y = r.top(); y <= r.bottom(); ++y)
        for (int x = r.left(); x <= r.right(); ++x) {
            if (std::any_of(skip.begin(), skip.end(), [&](const QRect& k) { return k.contains(x, y); }))
                continue;
            const glm::vec3 e = glm::abs(d.code(x, y) - d.expected(x, y, s));
            worst = std::max({worst, e.r, e.g, e.b});
        }
    return worst;
}

// How many pixels of a rectangle two settings' references tell apart by more than 4 code values:
// proves a pane check could fail if the wrong operator were drawn there.
int distinguishable(const Displayed& d, const QRect& r, const DisplaySettings& a, const DisplaySettings& b)
{
    int n = 0;
    for (int y = r.top(); y <= r.bottom(); ++y)
        for (int x = r.left(); x <= r.right(); ++x) {
            const glm::vec3 e = glm::abs(d.expected(x, y, a) - d.expected(x, y, b));
            n += std::max({e.r, e.g, e.b}) > 4.0f;
        }
    return n;
}

DisplaySettings look(Tonemapper t, float ev = 0.0f, DisplayView view = DisplayView::Image)
{
    DisplaySettings s;
    s.tonemapper = t;
    s.exposureEV = ev;
    s.view = view;
    return s;
}

void choose(QComboBox* box, const QVariant& data)
{
    const int i = box->findData(data);
    QVERIFY(i >= 0);
    box->setCurrentIndex(i);
    emit box->activated(i); // what a user's pick emits
}
} // namespace

class EditorCompareTest : public QObject {
    Q_OBJECT
    test::EditorFixture m_editor;
    MainWindow* window() { return m_editor.window(); }
    SceneDocument* doc() { return m_editor.document(); }
    ViewportWidget* view() { return m_editor.viewport(); }
    DisplayPanel* panel() { return window()->displayPanel(); }

    Displayed render(int w = kW, int h = kH) { return {m_editor.renderDisplay(w, h)}; }
    void undoAll() { m_editor.undoAll(); }
    // Wipe: Reinhard on the left (pane A = the main display settings), ACES Narkowicz on the right.
    void setUpWipe()
    {
        doc()->edit("test", [](SceneDescription& s) { s.display = look(Tonemapper::Reinhard, 1.0f); });
        choose(panel()->compareModeBox(), int(CompareView::Mode::Wipe));
        choose(panel()->compareTonemapperBox(1), int(Tonemapper::AcesNarkowicz));
        panel()->compareExposure(1)->spinBox()->setValue(1.0);
    }

private slots:
    void initTestCase() { QVERIFY(m_editor.open(QSize(1000, 700))); }
    void cleanup() { undoAll(); }

    void wipeHalvesMatchTheirOperators()
    {
        setUpWipe();
        const CompareView& c = doc()->scene().compare;
        QCOMPARE(c.mode, CompareView::Mode::Wipe);
        QCOMPARE(c.otherPanes[0].tonemapper, Tonemapper::AcesNarkowicz);
        QCOMPARE(c.otherPanes[0].exposureEV, 1.0f);
        const DisplaySettings left = doc()->scene().display, right = c.otherPanes[0];

        const Displayed d = render();
        const int split = edge(0.5f, kW);
        const QRect l(0, 0, split, kH), r(split, 0, kW - split, kH);
        const float errL = maxError(d, l, left), errR = maxError(d, r, right);
        qInfo("wipe: left (reinhard) max error %.2f, right (aces-narkowicz) %.2f code values", errL, errR);
        QVERIFY2(errL <= kTolerance, qPrintable(QString::number(errL)));
        QVERIFY2(errR <= kTolerance, qPrintable(QString::number(errR)));
        QVERIFY(distinguishable(d, l, left, right) > kW * kH / 10);
        QVERIFY(distinguishable(d, r, left, right) > kW * kH / 10);

        // The overlay names each pane.
        QLabel* a = view()->compareOverlay()->label(0);
        QLabel* b = view()->compareOverlay()->label(1);
        QVERIFY(a->isVisible() && b->isVisible() && !view()->compareOverlay()->label(2)->isVisible());
        // The full label is the tooltip; the text is elided only when a pane is too narrow for it.
        QVERIFY2(a->toolTip() == "A  Reinhard  +1.0 EV", qPrintable(a->toolTip()));
        QVERIFY2(b->toolTip() == "B  ACES (Narkowicz)  +1.0 EV", qPrintable(b->toolTip()));
        QVERIFY(a->text().startsWith("A") && b->text().startsWith("B"));
        QVERIFY(b->geometry().left() >= view()->width() / 2);
        QVERIFY(view()->compareOverlay()->divider()->isVisible());
    }

    void draggingTheDividerMovesTheBoundaryInOneUndoStep()
    {
        setUpWipe();
        const int steps = doc()->undoStack()->count();
        const int w = view()->width();
        const QPoint start(w / 2, view()->height() / 2);
        // Hovering near the divider offers the split cursor; far from it, the default one.
        QMouseEvent hover(QEvent::MouseMove, QPointF(start + QPoint(3, 0)), view()->mapToGlobal(QPointF(start)),
                          Qt::NoButton, Qt::NoButton, Qt::NoModifier);
        QApplication::sendEvent(view(), &hover);
        QCOMPARE(view()->cursor().shape(), Qt::SplitHCursor);
        const Camera camera = doc()->scene().camera;

        QTest::mousePress(view(), Qt::LeftButton, Qt::NoModifier, start + QPoint(3, 0));
        const int target = w / 4;
        for (int x : {w / 2 - 20, w / 3, target}) {
            const QPointF p(x, start.y());
            QMouseEvent drag(QEvent::MouseMove, p, view()->mapToGlobal(p), Qt::NoButton, Qt::LeftButton,
                             Qt::NoModifier);
            QApplication::sendEvent(view(), &drag);
        }
        QTest::mouseRelease(view(), Qt::LeftButton, Qt::NoModifier, QPoint(target, start.y()));
        const float divider = doc()->scene().compare.divider;
        QVERIFY2(std::abs(divider - float(target) / float(w)) < 1e-4f, qPrintable(QString::number(divider)));
        QVERIFY(doc()->scene().camera == camera); // a divider drag is not an orbit
        QCOMPARE(doc()->undoStack()->count(), steps + 1);

        const Displayed d = render();
        const int split = edge(divider, kW);
        QVERIFY(split < kW / 2 - 10);
        const DisplaySettings left = doc()->scene().display, right = doc()->scene().compare.otherPanes[0];
        // The columns between the new and the old boundary now show the right pane's operator.
        const QRect moved(split, 0, edge(0.5f, kW) - split, kH);
        QVERIFY(distinguishable(d, moved, left, right) > moved.width() * kH / 10);
        QVERIFY2(maxError(d, moved, right) <= kTolerance, qPrintable(QString::number(maxError(d, moved, right))));
        QVERIFY(maxError(d, QRect(0, 0, split, kH), left) <= kTolerance);
        QVERIFY(maxError(d, QRect(split, 0, kW - split, kH), right) <= kTolerance);

        // Undo: the divider first, then (through the earlier steps) the mode.
        doc()->undoStack()->undo();
        QCOMPARE(doc()->scene().compare.divider, 0.5f);
        QCOMPARE(doc()->scene().compare.mode, CompareView::Mode::Wipe);
        undoAll();
        QCOMPARE(doc()->scene().compare.mode, CompareView::Mode::Off);
        QCOMPARE(panel()->compareModeBox()->currentData().toInt(), int(CompareView::Mode::Off));
        QVERIFY(!view()->compareOverlay()->label(0)->isVisible());
        QVERIFY(!view()->compareOverlay()->divider()->isVisible());
    }

    void quadQuartersMatchTheirOperators()
    {
        doc()->edit("test", [](SceneDescription& s) { s.display = look(Tonemapper::Reinhard, 1.0f); });
        choose(panel()->compareModeBox(), int(CompareView::Mode::Quad));
        choose(panel()->compareTonemapperBox(1), int(Tonemapper::AcesNarkowicz));
        choose(panel()->compareTonemapperBox(2), int(Tonemapper::Hable));
        panel()->compareExposure(2)->spinBox()->setValue(2.0);
        choose(panel()->compareTonemapperBox(3), int(Tonemapper::PbrNeutral));
        choose(panel()->compareViewBox(3), int(DisplayView::FalseColour));
        const SceneDescription& s = doc()->scene();
        QCOMPARE(s.compare.otherPanes[1].exposureEV, 2.0f);
        QCOMPARE(s.compare.otherPanes[2].view, DisplayView::FalseColour);

        const Displayed d = render();
        const int mx = edge(0.5f, kW), my = kH - edge(0.5f, kH);
        // Reading order, as quadPanes(): top-left is pane A, then B, C, D.
        const QRect quarters[4] = {QRect(0, 0, mx, my), QRect(mx, 0, kW - mx, my), QRect(0, my, mx, kH - my),
                                   QRect(mx, my, kW - mx, kH - my)};
        for (int i = 0; i < 4; ++i) {
            const DisplaySettings& settings = comparePaneSettings(s, i);
            const float err = maxError(d, quarters[i], settings);
            qInfo("quad pane %c (%s): max error %.2f code values", 'A' + i,
                  tonemapperName(settings.tonemapper).data(), err);
            QVERIFY2(err <= kTolerance, qPrintable(QString("pane %1: %2").arg(i).arg(err)));
            // Each quarter's reference differs from its neighbour's there, so a swapped pane fails.
            const DisplaySettings& other = comparePaneSettings(s, (i + 1) % 4);
            QVERIFY2(distinguishable(d, quarters[i], settings, other) > 0, qPrintable(QString::number(i)));
        }
        for (int i = 0; i < 4; ++i)
            QVERIFY(view()->compareOverlay()->label(i)->isVisible());
        QVERIFY(!view()->compareOverlay()->divider()->isVisible());
    }

    void exportedComparisonHasPanesAndLabels()
    {
        setUpWipe();
        const QString path = m_editor.filePath("compare.png");
        constexpr int w = 320, h = 240;
        QString error;
        QVERIFY2(window()->exportComparison(path, w, h, &error), qPrintable(error));
        Displayed d;
        d.hdr = m_editor.lastHdrFrame(); // the export's own frame
        QCOMPARE(d.hdr.width, w);
        QCOMPARE(d.hdr.height, h);
        d.display = QImage(path).convertToFormat(QImage::Format_RGB888);
        QCOMPARE(d.display.size(), QSize(w, h));

        // Where the labels go (they depend only on the size and the scene).
        QImage scratch(w, h, QImage::Format_RGB888);
        const std::vector<QRect> boxes = paintCompareLabels(scratch, doc()->scene());
        QCOMPARE(boxes.size(), size_t(2));
        const int split = edge(0.5f, w);
        const DisplaySettings left = doc()->scene().display, right = doc()->scene().compare.otherPanes[0];
        const float errL = maxError(d, QRect(0, 0, split, h), left, boxes);
        const float errR = maxError(d, QRect(split, 0, w - split, h), right, boxes);
        qInfo("export: left max error %.2f, right %.2f code values outside the labels", errL, errR);
        QVERIFY2(errL <= kTolerance && errR <= kTolerance, qPrintable(QString("%1 %2").arg(errL).arg(errR)));
        // Each label box holds white text on a dark box: not the rendered pane.
        for (const QRect& box : boxes) {
            QVERIFY(!box.isEmpty());
            int text = 0, changed = 0;
            for (int y = box.top(); y <= box.bottom(); ++y)
                for (int x = box.left(); x <= box.right(); ++x) {
                    const glm::vec3 c = d.code(x, y);
                    text += std::min({c.r, c.g, c.b}) > 200.0f;
                    const glm::vec3 e = glm::abs(c - d.expected(x, y, box.left() < split ? left : right));
                    changed += std::max({e.r, e.g, e.b}) > 8.0f;
                }
            QVERIFY2(text > 20, qPrintable(QString::number(text)));
            QVERIFY2(changed > box.width() * box.height() / 2, qPrintable(QString::number(changed)));
        }

        // With the comparison off there is nothing to export, and the message names the file.
        undoAll();
        QVERIFY(!window()->exportComparison(m_editor.filePath("off.png"), w, h, &error));
        QVERIFY2(error.contains("off.png") && error.contains("no comparison"), qPrintable(error));
        QVERIFY(!QFileInfo::exists(m_editor.filePath("off.png")));
    }

    void cleanupTestCase() { m_editor.closeWindow(); }
};

// The editor's GL 4.5 core format must be the default before QTEST_MAIN makes the application.
Q_CONSTRUCTOR_FUNCTION(configureSurfaceFormat)
QTEST_MAIN(EditorCompareTest)
#include "test_editor_compare.moc"
