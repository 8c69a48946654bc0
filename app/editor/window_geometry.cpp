#include "editor/window_geometry.h"

#include <QGuiApplication>
#include <QScreen>
#include <QWidget>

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

} // namespace lookbench::editor
