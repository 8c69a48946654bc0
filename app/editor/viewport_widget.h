#pragma once

#include <QOpenGLWidget>

namespace lookbench::editor {

// Hosts the renderer. It only forwards to it inside initializeGL / resizeGL / paintGL and never calls
// GL itself; update() is called only when something changed, so an idle editor draws nothing.
class ViewportWidget : public QOpenGLWidget {
    Q_OBJECT
public:
    explicit ViewportWidget(QWidget* parent = nullptr);
    ~ViewportWidget() override;
    int framesRendered() const { return m_framesRendered; }

protected:
    void initializeGL() override;
    void resizeGL(int w, int h) override;
    void paintGL() override;

private:
    int m_framesRendered = 0;
};

} // namespace lookbench::editor
