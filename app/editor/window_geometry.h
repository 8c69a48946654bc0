#pragma once
// The main window's first size: most of the screen it opens on, centred (later runs restore the
// geometry they left, MainWindow::restoreSettings).

class QWidget;

namespace lookbench::editor {

constexpr double kFirstLaunchScreenFraction = 0.85;

void placeOnFirstLaunch(QWidget* window, double fraction = kFirstLaunchScreenFraction);

} // namespace lookbench::editor
