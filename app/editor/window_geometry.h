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
void narrowSideDocks(QMainWindow* window, int width = 300);
// The same once the window is first shown (its dock layout is settled only then); for a first launch,
// when no saved layout was restored.
void narrowSideDocksWhenShown(QMainWindow* window, int width = 300);
// Lets every dock's panel be narrower (issue 19: the viewport gets at least 60 % of the first
// window): combo boxes size to a short minimum and elide instead of to their longest entry, and form
// rows put the label above the field when the dock is too narrow for both side by side.
void compactDockPanels(QMainWindow* window);

} // namespace lookbench::editor
