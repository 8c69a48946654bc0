#pragma once
// The main window's first size: most of the screen it opens on, centred (later runs restore the
// geometry they left, MainWindow::restoreSettings).

class QMainWindow;
class QWidget;

namespace lookbench::editor {

constexpr double kFirstLaunchScreenFraction = 0.85;

void placeOnFirstLaunch(QWidget* window, double fraction = kFirstLaunchScreenFraction);
// Narrows the left and right dock areas to `width` pixels each (never below the minimum of a panel
// tabbed there) so the viewport gets the room; restoreState() later puts back a layout the user made.
void narrowSideDocks(QMainWindow* window, int width = 330);

} // namespace lookbench::editor
