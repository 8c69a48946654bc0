#include "editor/editor_main.h"

#include "editor/main_window.h"

#include <QApplication>
#include <QMessageBox>
#include <QSurfaceFormat>

#include <cstdio>

namespace lookbench::editor {

void configureSurfaceFormat()
{
    // Must precede QApplication so every context (and QOpenGLWidget's) is 4.5 core.
    QSurfaceFormat format;
    format.setRenderableType(QSurfaceFormat::OpenGL);
    format.setVersion(4, 5);
    format.setProfile(QSurfaceFormat::CoreProfile);
    format.setDepthBufferSize(24);
    QSurfaceFormat::setDefaultFormat(format);
    // Per-monitor scale factors: the viewport renders at device pixels (width * devicePixelRatio).
    QApplication::setHighDpiScaleFactorRoundingPolicy(Qt::HighDpiScaleFactorRoundingPolicy::PassThrough);
}

// Without a display server QApplication aborts; say so and point at the headless commands instead.
bool haveDisplay()
{
    const QByteArray platform = qgetenv("QT_QPA_PLATFORM");
    if (!platform.isEmpty() && !platform.startsWith("xcb") && !platform.startsWith("wayland"))
        return true; // offscreen, minimal, eglfs...: the platform plugin needs no server
    return !qgetenv("DISPLAY").isEmpty() || !qgetenv("WAYLAND_DISPLAY").isEmpty();
}

int run(int argc, char** argv)
{
    if (!haveDisplay()) {
        std::fprintf(stderr, "lookbench: cannot open the editor: no display (DISPLAY and WAYLAND_DISPLAY are not "
                             "set). The commands run headless; see 'lookbench --help'.\n");
        return 1;
    }
    configureSurfaceFormat();
    QApplication app(argc, argv);
    QApplication::setApplicationName("Lookbench");
    QApplication::setOrganizationName("Lookbench");
    QApplication::setApplicationVersion(LOOKBENCH_VERSION);
    MainWindow window;
    window.show();
    // `lookbench material.json` or `lookbench scene.lookbench` opens it; an error is shown and the
    // default scene stays.
    const QStringList args = QApplication::arguments();
    if (args.size() > 1) {
        QString error;
        const bool look = args.at(1).endsWith(".lookbench", Qt::CaseInsensitive);
        if (!(look ? window.openLook(args.at(1), &error) : window.openMaterial(args.at(1), &error)))
            QMessageBox::warning(&window, look ? QObject::tr("Open look") : QObject::tr("Open material"), error);
    }
    return app.exec();
}

} // namespace lookbench::editor
