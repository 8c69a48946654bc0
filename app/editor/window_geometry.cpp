#include "editor/window_geometry.h"

#include <QDockWidget>
#include <QGuiApplication>
#include <QMainWindow>
#include <QScreen>
#include <QScrollArea>
#include <QScrollBar>
#include <QWidget>

#include <algorithm>
#include <cmath>

namespace lookbench::editor {

void placeOnFirstLaunch(QWidget* window, double fraction)
{
    QScreen* screen = window->screen() ? window->screen() : QGuiApplication::primaryScreen();
    if (!screen) {
        window->resize(1280, 800);
        return;
    }
    const QRect available = screen->availableGeometry();
    QSize size(int(std::lround(available.width() * fraction)), int(std::lround(available.height() * fraction)));
    size = size.expandedTo(window->minimumSizeHint()).boundedTo(available.size());
    window->resize(size);
    // The frame is not known before the window is shown: centre the client area, near enough.
    window->move(available.center() - QPoint(size.width() / 2, size.height() / 2));
}

void narrowSideDocks(QMainWindow* window, int width)
{
    // Per side, the widest minimum of the docks tabbed there: a dock that scrolls sideways is worse.
    QList<QDockWidget*> docks;
    QList<int> widths;
    for (Qt::DockWidgetArea area : {Qt::LeftDockWidgetArea, Qt::RightDockWidgetArea}) {
        QDockWidget* first = nullptr;
        int wanted = width;
        for (QDockWidget* dock : window->findChildren<QDockWidget*>()) {
            if (window->dockWidgetArea(dock) != area)
                continue;
            first = first ? first : dock;
            if (auto* scroll = qobject_cast<QScrollArea*>(dock->widget()); scroll && scroll->widget())
                wanted = std::max(wanted, scroll->widget()->minimumSizeHint().width() +
                                              scroll->verticalScrollBar()->sizeHint().width() + 2 * scroll->frameWidth() + 2);
        }
        if (first) {
            docks << first;
            widths << wanted;
        }
    }
    window->resizeDocks(docks, widths, Qt::Horizontal);
}

} // namespace lookbench::editor
