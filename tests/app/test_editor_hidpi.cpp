// The viewport at a device pixel ratio of 2 (QT_SCALE_FACTOR=2, set before the application starts):
// the renderer draws at device pixels, so the frame has twice the widget's logical size.
#include "editor/editor_main.h"
#include "editor/viewport/viewport_widget.h"
#include "support/editor/editor_fixture.h"

#include <QApplication>
#include <QTest>

using namespace lookbench::editor;

class EditorHiDpiTest : public QObject {
    Q_OBJECT
private slots:
    void rendersAtDevicePixels()
    {
        lookbench::test::EditorFixture editor;
        QVERIFY(editor.show());
        QVERIFY(editor.waitForEnvironment());
        ViewportWidget* view = editor.viewport();
        QCOMPARE(view->devicePixelRatioF(), 2.0);
        const QImage shown = view->grabFramebuffer();
        QCOMPARE(shown.width(), 2 * view->width());
        QCOMPARE(shown.height(), 2 * view->height());
        const lookbench::test::HdrFrame hdr = editor.lastHdrFrame();
        QCOMPARE(hdr.width, 2 * view->width());
        QCOMPARE(hdr.height, 2 * view->height());
        // The sphere sits in the middle of the full device-pixel frame, not in a corner quarter.
        const float centre = hdr.centre().g, quarter = hdr.at(hdr.width / 4, hdr.height / 4).g;
        QVERIFY(centre > 0.02f);
        const QColor mid = shown.pixelColor(shown.width() / 2, shown.height() / 2);
        QVERIFY(mid.red() + mid.green() + mid.blue() > 30);
        QVERIFY(std::abs(centre - quarter) > 1e-4f);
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
