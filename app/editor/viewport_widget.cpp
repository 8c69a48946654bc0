#include "editor/viewport_widget.h"

namespace lookbench::editor {

ViewportWidget::ViewportWidget(QWidget* parent) : QOpenGLWidget(parent)
{
    setMinimumSize(320, 240);
}

ViewportWidget::~ViewportWidget() = default;

void ViewportWidget::initializeGL() {}

void ViewportWidget::resizeGL(int, int) {}

void ViewportWidget::paintGL()
{
    ++m_framesRendered;
}

} // namespace lookbench::editor
