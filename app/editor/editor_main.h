#pragma once

namespace lookbench::editor {
// Creates the QApplication (after setting the default GL 4.5 core surface format), shows the main
// window and runs the event loop. argv may name a material JSON to open.
int run(int argc, char** argv);

// The GL 4.5 core default surface format (and the HiDPI policy); must run before the QApplication
// exists. run() calls it; the widget tests call it from a static constructor.
void configureSurfaceFormat();
} // namespace lookbench::editor
