#include "editor/editor_main.h"

#include "editor/main_window.h"

#include <QApplication>
#include <QSurfaceFormat>

namespace lookbench::editor {

int run(int argc, char** argv)
{
    // Must precede QApplication so every context (and QOpenGLWidget's) is 4.5 core.
    QSurfaceFormat format;
    format.setRenderableType(QSurfaceFormat::OpenGL);
    format.setVersion(4, 5);
    format.setProfile(QSurfaceFormat::CoreProfile);
    format.setDepthBufferSize(24);
    QSurfaceFormat::setDefaultFormat(format);

    QApplication app(argc, argv);
    QApplication::setApplicationName("Lookbench");
    QApplication::setOrganizationName("Lookbench");
    QApplication::setApplicationVersion(LOOKBENCH_VERSION);
    MainWindow window;
    window.show();
    return app.exec();
}

} // namespace lookbench::editor
