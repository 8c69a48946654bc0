#pragma once

namespace lookbench::editor {
// Creates the QApplication (after setting the default GL 4.5 core surface format), shows the main
// window and runs the event loop. argv may name a material JSON to open.
int run(int argc, char** argv);
} // namespace lookbench::editor
