#include "editor/main_window.h"

#include "editor/viewport_widget.h"

namespace lookbench::editor {

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent)
{
    setWindowTitle("Lookbench");
    m_viewport = new ViewportWidget(this);
    setCentralWidget(m_viewport);
    resize(1280, 800);
}

} // namespace lookbench::editor
