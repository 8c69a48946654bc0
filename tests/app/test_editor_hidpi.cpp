// The viewport at a device pixel ratio of 2 (QT_SCALE_FACTOR=2, set before the application starts):
// the renderer draws at device pixels, so the frame has twice the widget's logical size.
#include "editor/document/scene_document.h"
#include "editor/editor_main.h"
#include "editor/main_window.h"
#include "editor/viewport/environment_loader.h"
#include "editor/viewport/viewport_widget.h"

#include <QApplication>
#include <QSettings>
#include <QTemporaryDir>
#include <QTest>

using namespace lookbench::editor;

class EditorHiDpiTest : public QObject {
    Q_OBJECT
private slots:
    void rendersAtDevicePixels()
    {
        QTemporaryDir dir;
        MainWindow window(nullptr, std::make_shared<QSettings>(dir.filePath("s.ini"), QSettings::IniFormat));
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QTRY_VERIFY_WITH_TIMEOUT(window.viewport()->hasEnvironment() && !window.environmentLoader()->isBusy(), 180000);
        ViewportWidget* view = window.viewport();
        QCOMPARE(view->devicePixelRatioF(), 2.0);
        const QImage shown = view->grabFramebuffer();
        QCOMPARE(shown.width(), 2 * view->width());
        QCOMPARE(shown.height(), 2 * view->height());
        int w = 0, h = 0;
        const std::vector<float> hdr = view->lastHdrFrame(&w, &h);
        QCOMPARE(w, 2 * view->width());
        QCOMPARE(h, 2 * view->height());
        // The sphere sits in the middle of the full device-pixel frame, not in a corner quarter.
        const size_t centre = (size_t(h / 2) * size_t(w) + size_t(w / 2)) * 3;
        const size_t quarter = (size_t(h / 4) * size_t(w) + size_t(w / 4)) * 3;
        QVERIFY(hdr[centre + 1] > 0.02f);
        const QColor mid = shown.pixelColor(shown.width() / 2, shown.height() / 2);
        QVERIFY(mid.red() + mid.green() + mid.blue() > 30);
        QVERIFY(std::abs(hdr[centre + 1] - hdr[quarter + 1]) > 1e-4f);
        window.setSavePrompt([](const QString&) { return QMessageBox::Discard; });
    }
};

int main(int argc, char** argv)
{
    qputenv("QT_SCALE_FACTOR", "2");
    configureSurfaceFormat();
    QApplication app(argc, argv);
    EditorHiDpiTest test;
    return QTest::qExec(&test, argc, argv);
}

#include "test_editor_hidpi.moc"
