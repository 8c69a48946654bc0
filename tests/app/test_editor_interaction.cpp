// The editor driven as a user would: glTF models opened (and undone), files dropped on the window
// and on a texture slot, and the viewport's mouse and keyboard navigation, checked on the document
// and on the pixels the viewport renders.
#include "editor/document/scene_document.h"
#include "editor/editor_main.h"
#include "editor/main_window.h"
#include "editor/panels/material_panel.h"
#include "editor/panels/texture_slot_widget.h"
#include "editor/viewport/model_loader.h"
#include "editor/viewport/viewport_widget.h"
#include "gltf/model_data.h"
#include "scene/framing.h"
#include "support/editor/editor_fixture.h"
#include "support/test_support.h"

#include <QMimeData>
#include <QStatusBar>
#include <QSignalSpy>
#include <QTest>

using namespace lookbench;
using namespace lookbench::editor;

namespace {
constexpr int kW = 96, kH = 72;
QString writeChecker(const QString& path)
{
    QImage image(32, 32, QImage::Format_RGB32);
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 32; ++x)
            image.setPixel(x, y, ((x / 4) + (y / 4)) % 2 ? qRgb(240, 240, 240) : qRgb(10, 10, 10));
    image.save(path);
    return path;
}
} // namespace

class EditorInteractionTest : public QObject {
    Q_OBJECT
    test::EditorFixture m_editor;
    MainWindow* window() { return m_editor.window(); }
    SceneDocument* doc() { return m_editor.document(); }
    ViewportWidget* view() { return m_editor.viewport(); }
    // The centre pixel of the current scene rendered off screen.
    glm::vec3 centre() { return m_editor.renderHdr(kW, kH).centre(); }

private slots:
    void initTestCase() { QVERIFY(m_editor.open()); }

    void openModelShowsItAndUndoRemovesIt()
    {
        doc()->edit("hide sphere", [](SceneDescription& s) { s.objects.showSphere = false; });
        const glm::vec3 empty = centre();
        const QString quad = QString::fromStdString(test::testDataPath("scene_red_quad.gltf"));
        window()->openModel(quad);
        QTRY_VERIFY_WITH_TIMEOUT(!window()->modelLoader()->isBusy() && window()->modelLoader()->current(), 30000);
        QCOMPARE(QString::fromStdString(doc()->scene().objects.modelPath), QFileInfo(quad).absoluteFilePath());
        // The quad's own material is red (baseColorFactor 1, 0, 0) and it faces the default camera.
        const glm::vec3 red = centre();
        QVERIFY2(red.r > 0.05f && red.r > 3.0f * red.g && red.r > 3.0f * red.b,
                 qPrintable(QString("%1 %2 %3").arg(red.r).arg(red.g).arg(red.b)));
        // Frame (F) centres the model on screen (its bounds are [-1, 1] x [-1, 1] x 0).
        const Camera start = doc()->scene().camera;
        Camera away = start;
        away.target = glm::vec3(5.0f);
        doc()->setCamera(away);
        QTest::keyClick(view(), Qt::Key_F);
        const std::optional<glm::vec4> r = projectedBox(doc()->scene().camera, Box{{-1, -1, 0}, {1, 1, 0}},
                                                        float(view()->width()) / float(view()->height()));
        QVERIFY(r && std::abs(r->x + r->z) < 0.02f && std::abs(r->y + r->w) < 0.02f);
        doc()->undoStack()->undo(); // F is a camera move of its own in the history
        QVERIFY(doc()->scene().camera == away);
        doc()->setCamera(start);
        // Undo of "Open model" takes it out of the scene; redo brings it back from the cache at once.
        doc()->undoStack()->undo();
        QVERIFY(doc()->scene().objects.modelPath.empty());
        QVERIFY(!window()->modelLoader()->current());
        QVERIFY(glm::length(centre() - empty) < 1e-4f);
        doc()->undoStack()->redo();
        QVERIFY(window()->modelLoader()->current());
        QVERIFY(!window()->modelLoader()->isBusy());
        QVERIFY(glm::length(centre() - red) < 1e-4f);
    }

    void brokenModelIsReportedAndChangesNothing()
    {
        const QString bad = m_editor.filePath("broken.gltf");
        QVERIFY(test::writeTextFile(bad.toStdString(), "{ \"asset\": "));
        const SceneDescription before = doc()->scene();
        QSignalSpy finished(window()->modelLoader(), &ModelLoader::finished);
        window()->openModel(bad);
        QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 30000);
        QCOMPARE(finished.first().at(1).toBool(), false);
        QVERIFY2(finished.first().at(0).toString().contains("broken.gltf"), qPrintable(finished.first().at(0).toString()));
        QVERIFY(doc()->scene() == before);
    }

    void droppedFilesGoWhereTheyBelong()
    {
        const QString checker = writeChecker(m_editor.filePath("checker.png"));
        // A real drop event on the Normal slot.
        TextureSlotWidget* normal = window()->materialPanel()->slotWidget(TextureSlot::Normal);
        QMimeData mime;
        mime.setUrls({QUrl::fromLocalFile(checker)});
        QDragEnterEvent enter(QPoint(5, 5), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(normal, &enter);
        QVERIFY(enter.isAccepted());
        QDropEvent drop(QPointF(5, 5), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(normal, &drop);
        QCOMPARE(QString::fromStdString(doc()->scene().material.texture(TextureSlot::Normal).path), checker);
        // On the window: an image becomes the base colour, a JSON is opened as the material.
        window()->openDroppedFiles({checker});
        QCOMPARE(QString::fromStdString(doc()->scene().material.texture(TextureSlot::BaseColor).path), checker);
        const QString json = m_editor.filePath("dropped.json");
        QString error;
        QVERIFY2(window()->saveMaterialAs(json, &error), qPrintable(error));
        doc()->edit("rough", [](SceneDescription& s) { s.material.roughness = 0.77f; });
        QMimeData jsonMime;
        jsonMime.setUrls({QUrl::fromLocalFile(json)});
        // Qt delivers a drop to the widget that accepted the drag's enter event: enter first.
        QDragEnterEvent windowEnter(QPoint(20, 20), Qt::CopyAction, &jsonMime, Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(window(), &windowEnter);
        QVERIFY(windowEnter.isAccepted());
        QDropEvent windowDrop(QPointF(20, 20), Qt::CopyAction, &jsonMime, Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(window(), &windowDrop);
        QVERIFY2(windowDrop.isAccepted(), qPrintable(window()->statusBar()->currentMessage()));
        QCOMPARE(doc()->materialPath(), QFileInfo(json).absoluteFilePath());
        QCOMPARE(doc()->scene().material.roughness, 0.5f);
        QVERIFY(!doc()->isMaterialModified()); // the HDRI and model dropped above are look changes
        QCOMPARE(QString::fromStdString(doc()->scene().material.texture(TextureSlot::Normal).path), checker);
    }

    void mouseOrbitsAndCtrlDragMovesTheLight()
    {
        view()->setFocus();
        const Camera before = doc()->scene().camera;
        const int steps = doc()->undoStack()->count();
        const QPoint c = view()->rect().center();
        QTest::mousePress(view(), Qt::LeftButton, Qt::NoModifier, c);
        QMouseEvent move(QEvent::MouseMove, QPointF(c + QPoint(40, 0)), view()->mapToGlobal(QPointF(c + QPoint(40, 0))),
                         Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(view(), &move);
        QTest::mouseRelease(view(), Qt::LeftButton, Qt::NoModifier, c + QPoint(40, 0));
        // 40 px at 0.3 degrees per pixel; the drag is one undo entry of the look (issue 18).
        QVERIFY2(std::abs(doc()->scene().camera.yawDegrees - (before.yawDegrees - 12.0f)) < 1e-4f,
                 qPrintable(QString::number(doc()->scene().camera.yawDegrees)));
        QCOMPARE(doc()->undoStack()->count(), steps + 1);
        QCOMPARE(doc()->undoStack()->undoText(), QString("Orbit camera (look)"));
        doc()->undoStack()->undo();
        QVERIFY(doc()->scene().camera == before);

        const glm::vec3 light = doc()->scene().light.position;
        QTest::mousePress(view(), Qt::LeftButton, Qt::ControlModifier, c);
        for (int i = 1; i <= 3; ++i) {
            const QPointF p(c + QPoint(10 * i, 0));
            QMouseEvent drag(QEvent::MouseMove, p, view()->mapToGlobal(p), Qt::NoButton, Qt::LeftButton,
                             Qt::ControlModifier);
            QApplication::sendEvent(view(), &drag);
        }
        QTest::mouseRelease(view(), Qt::LeftButton, Qt::ControlModifier, c + QPoint(30, 0));
        QVERIFY(glm::length(doc()->scene().light.position - light) > 0.05f);
        QCOMPARE(doc()->undoStack()->count(), steps + 1); // one drag, one undo step
        doc()->undoStack()->undo();
        QVERIFY(doc()->scene().light.position == light);

        const float distance = doc()->scene().camera.distance;
        QWheelEvent wheel(QPointF(c), view()->mapToGlobal(QPointF(c)), QPoint(), QPoint(0, 120), Qt::NoButton,
                          Qt::NoModifier, Qt::NoScrollPhase, false);
        QApplication::sendEvent(view(), &wheel);
        QVERIFY(std::abs(doc()->scene().camera.distance - distance / 1.1f) < 1e-4f);
        QTest::keyClick(view(), Qt::Key_Home);
        QVERIFY(doc()->scene().camera ==
                defaultEditorCamera(Camera{}.fovYDegrees, float(view()->width()) / float(view()->height())));
    }
};

// The editor's GL 4.5 core format must be the default before QTEST_MAIN makes the application.
Q_CONSTRUCTOR_FUNCTION(configureSurfaceFormat)
QTEST_MAIN(EditorInteractionTest)
#include "test_editor_interaction.moc"
