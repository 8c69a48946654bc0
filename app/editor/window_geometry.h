#pragma once
// The main window's first size: most of the screen it opens on, centred (later runs restore the
// geometry they left, MainWindow::restoreSettings).

#include <QList>

class QDockWidget;
class QMainWindow;
class QWidget;

namespace lookbench::editor {

constexpr double kFirstLaunchScreenFraction = 0.85;

void placeOnFirstLaunch(QWidget* window, double fraction = kFirstLaunchScreenFraction);
// Narrows the side docks to `width` pixels each (within their minimum) so the viewport gets the
// room; restoreState() later puts back a layout the user made.
void narrowSideDocks(QMainWindow* window, const QList<QDockWidget*>& sideDocks, int width = 330);

} // namespace lookbench::editor
