// The first window on a 1920 x 1080 screen (Xvfb): the viewport is the larger part of it (at least 60 %
// of the width), no dock scrolls sideways; and the colour editor is a non-modal tool window, so the
// viewport still orbits while it is open.
#include "editor/document/scene_document.h"
#include "editor/editor_main.h"
#include "editor/main_window.h"
#include "editor/panels/material_panel.h"
#include "editor/viewport/viewport_widget.h"
#include "editor/widgets/color_button.h"
#include "editor/widgets/color_edit_dialog.h"
#include "support/editor/editor_fixture.h"

#include <QApplication>
#include <QDockWidget>
#include <QMap>
#include <QMouseEvent>
#include <QScreen>
#include <QScrollArea>
#include <QScrollBar>
#include <QTest>

using namespace lookbench;
using namespace lookbench::editor;

class EditorLayoutTest : public QObject {
    Q_OBJECT
    test::EditorFixture m_editor;
    MainWindow* window() { return m_editor.window(); }
    ViewportWidget* view() { return m_editor.viewport(); }

private slots:
    void firstLaunchGivesTheViewportMostOfTheWidth()
    {
        QVERIFY(m_editor.show()); // no size: as a first launch opens it
        QTRY_VERIFY(view()->width() > 0);
        QTest::qWait(100); // the dock layout settles after the first show
        const QRect available = window()->screen()->availableGeometry();
        qInfo("screen %dx%d, window %dx%d, viewport %dx%d (%.0f %% of the width)", available.width(),
              available.height(), window()->width(), window()->height(), view()->width(), view()->height(),
              100.0 * view()->width() / window()->width());
        // Per side, the dock area's width (the raised tab's; the others are hidden behind it).
        QMap<int, int> areaWidth;
        for (QDockWidget* dock : window()->docks())
            if (dock->isVisible() && !dock->visibleRegion().isEmpty())
                areaWidth[int(window()->dockWidgetArea(dock))] = std::max(areaWidth[int(window()->dockWidgetArea(dock))], dock->width());
        for (QDockWidget* dock : window()->docks()) {
            const int area = int(window()->dockWidgetArea(dock));
            if (!dock->isVisible() || (area != Qt::LeftDockWidgetArea && area != Qt::RightDockWidgetArea))
                continue;
            auto* scroll = qobject_cast<QScrollArea*>(dock->widget());
            QVERIFY(scroll);
            const int needs = scroll->widget()->minimumSizeHint().width();
            qInfo("  %s: its panel needs %d of the side's %d px", qPrintable(dock->objectName()), needs, areaWidth[area]);
            // No dock scrolls sideways: the side is as wide as its widest panel needs (and a scroll bar).
            QVERIFY2(needs + scroll->verticalScrollBar()->sizeHint().width() <= areaWidth[area],
                     qPrintable(dock->objectName()));
        }
        QVERIFY2(view()->width() >= 0.6 * window()->width(), qPrintable(QString::number(view()->width())));
    }

    void theColourEditorIsANonModalToolWindowThatLeavesTheViewportOrbiting()
    {
        QVERIFY(m_editor.waitForRenderer());
        ColorButton* swatch = window()->materialPanel()->findChild<ColorButton*>();
        QVERIFY(swatch);
        QTest::mouseClick(swatch, Qt::LeftButton);
        ColorEditDialog* dialog = swatch->dialog();
        QVERIFY(dialog);
        QVERIFY(QTest::qWaitForWindowExposed(dialog));
        QCOMPARE(dialog->windowModality(), Qt::NonModal);
        QVERIFY(!dialog->isModal());
        QVERIFY(dialog->windowFlags().testFlag(Qt::Tool)); // stays above the main window, no taskbar entry
        QCOMPARE(QApplication::activeModalWidget(), nullptr);

        // An orbit drag in the viewport with the editor open moves the camera.
        const Camera before = m_editor.document()->scene().camera;
        const QPoint c(view()->width() / 2, view()->height() / 2);
        QTest::mousePress(view(), Qt::LeftButton, Qt::NoModifier, c);
        const QPointF to(c + QPoint(60, 0));
        QMouseEvent move(QEvent::MouseMove, to, view()->mapToGlobal(to), Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(view(), &move);
        QTest::mouseRelease(view(), Qt::LeftButton, Qt::NoModifier, to.toPoint());
        QVERIFY(!(m_editor.document()->scene().camera == before));
        QVERIFY(dialog->isVisible()); // still open beside it

        // A live edit in the editor still reaches the material, and closing it ends the session.
        dialog->setHex("#B03020");
        QCOMPARE(swatch->swatchColor(), QColor("#B03020"));
        dialog->reject();
        QTRY_VERIFY(!swatch->dialog());
    }
};

// The editor's GL 4.5 core format must be the default before QTEST_MAIN makes the application.
Q_CONSTRUCTOR_FUNCTION(configureSurfaceFormat)
QTEST_MAIN(EditorLayoutTest)
#include "test_editor_layout.moc"
