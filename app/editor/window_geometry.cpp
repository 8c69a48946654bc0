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

void narrowSideDocks(QMainWindow* window, const QList<QDockWidget*>& sideDocks, int width)
{
    QList<QDockWidget*> docks;
    QList<int> widths;
    for (QDockWidget* dock : sideDocks) {
        if (!dock)
            continue;
        // Never narrower than the panel's own minimum: a dock that scrolls sideways is worse.
        int wanted = width;
        if (auto* scroll = qobject_cast<QScrollArea*>(dock->widget()); scroll && scroll->widget())
            wanted = std::max(wanted, scroll->widget()->minimumSizeHint().width() +
                                          scroll->verticalScrollBar()->sizeHint().width() + 2 * scroll->frameWidth() + 2);
        docks << dock;
        widths << wanted;
    }
    window->resizeDocks(docks, widths, Qt::Horizontal);
}

} // namespace lookbench::editor
