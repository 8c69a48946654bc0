#pragma once

#include <QMainWindow>

namespace lookbench::editor {

class ViewportWidget;

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(QWidget* parent = nullptr);
    ViewportWidget* viewport() const { return m_viewport; }

private:
    ViewportWidget* m_viewport = nullptr;
};

} // namespace lookbench::editor
