// The editor's first look and model framing (issue 19), on the real window under Xvfb: the first
// window fills most of the screen and later ones restore their geometry; the default scene shows
// the sphere resting on the ground with room around it; opening a glTF model (a box built here)
// hides the preview sphere, moves the ground under the model and frames it, with the eye outside;
// Frame visible (F) fills 70 % of the view; the Sphere toggle brings the sphere back beside it.
#include "editor/document/scene_document.h"
#include "editor/editor_main.h"
#include "editor/main_window.h"
#include "editor/panels/object_panel.h"
#include "editor/viewport/model_loader.h"
#include "editor/viewport/viewport_widget.h"
#include "gltf/model_data.h"
#include "scene/camera.h"
#include "scene/framing.h"
#include "support/editor/editor_fixture.h"
#include "support/test_support.h"

#include <QCheckBox>
#include <QScreen>
#include <QTest>
#include <QUndoStack>

#include <nlohmann/json.hpp>

#include <cstring>
#include <vector>

using namespace lookbench;
using namespace lookbench::editor;

namespace {

std::string base64(const std::vector<unsigned char>& data)
{
    return QByteArray(reinterpret_cast<const char*>(data.data()), qsizetype(data.size())).toBase64().toStdString();
}

// A closed box from `lo` to `hi` as a .gltf with an embedded buffer (positions, normals, indices).
std::string writeBoxGltf(const std::string& path, glm::vec3 lo, glm::vec3 hi)
{
    std::vector<float> positions, normals;
    std::vector<unsigned short> indices;
    for (int axis = 0; axis < 3; ++axis)
        for (int side = 0; side < 2; ++side) {
            const int u = (axis + 1) % 3, v = (axis + 2) % 3;
            const auto base = static_cast<unsigned short>(positions.size() / 3);
            for (int k = 0; k < 4; ++k) {
                glm::vec3 p;
                p[axis] = side ? hi[axis] : lo[axis];
                p[u] = (k == 1 || k == 2) ? hi[u] : lo[u];
                p[v] = (k >= 2) ? hi[v] : lo[v];
                glm::vec3 n(0.0f);
                n[axis] = side ? 1.0f : -1.0f;
                positions.insert(positions.end(), {p.x, p.y, p.z});
                normals.insert(normals.end(), {n.x, n.y, n.z});
            }
            // Counter-clockwise seen from outside.
            if (side)
                indices.insert(indices.end(), {base, static_cast<unsigned short>(base + 1), static_cast<unsigned short>(base + 2),
                                               base, static_cast<unsigned short>(base + 2), static_cast<unsigned short>(base + 3)});
            else
                indices.insert(indices.end(), {base, static_cast<unsigned short>(base + 2), static_cast<unsigned short>(base + 1),
                                               base, static_cast<unsigned short>(base + 3), static_cast<unsigned short>(base + 2)});
        }
    std::vector<unsigned char> buffer(positions.size() * 4 + normals.size() * 4 + indices.size() * 2);
    std::memcpy(buffer.data(), positions.data(), positions.size() * 4);
    std::memcpy(buffer.data() + positions.size() * 4, normals.data(), normals.size() * 4);
    std::memcpy(buffer.data() + (positions.size() + normals.size()) * 4, indices.data(), indices.size() * 2);
    const size_t bytes = positions.size() * 4;
    using nlohmann::json;
    const json doc = {
        {"asset", {{"version", "2.0"}}},
        {"scene", 0},
        {"scenes", json::array({{{"nodes", {0}}}})},
        {"nodes", json::array({{{"mesh", 0}}})},
        {"meshes", json::array({{{"primitives", json::array({{{"attributes", {{"POSITION", 0}, {"NORMAL", 1}}},
                                                              {"indices", 2}}})}}})},
        {"buffers", json::array({{{"byteLength", buffer.size()},
                                  {"uri", "data:application/octet-stream;base64," + base64(buffer)}}})},
        {"bufferViews", json::array({{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", bytes}},
                                     {{"buffer", 0}, {"byteOffset", bytes}, {"byteLength", bytes}},
                                     {{"buffer", 0}, {"byteOffset", 2 * bytes}, {"byteLength", indices.size() * 2}}})},
        {"accessors", json::array({{{"bufferView", 0}, {"componentType", 5126}, {"count", positions.size() / 3},
                                    {"type", "VEC3"}, {"min", {lo.x, lo.y, lo.z}}, {"max", {hi.x, hi.y, hi.z}}},
                                   {{"bufferView", 1}, {"componentType", 5126}, {"count", normals.size() / 3}, {"type", "VEC3"}},
                                   {{"bufferView", 2}, {"componentType", 5123}, {"count", indices.size()}, {"type", "SCALAR"}}})},
    };
    if (!test::writeTextFile(path, doc.dump()))
        qFatal("could not write %s", path.c_str());
    return path;
}

bool eyeInside(const Camera& c, const Box& b)
{
    const glm::vec3 e = cameraPosition(c);
    return glm::all(glm::greaterThanEqual(e, b.min)) && glm::all(glm::lessThanEqual(e, b.max));
}

QString rectText(const std::optional<glm::vec4>& r)
{
    return r ? QString("%1 %2 %3 %4").arg(r->x).arg(r->y).arg(r->z).arg(r->w) : QString("behind");
}
} // namespace

class EditorFramingTest : public QObject {
    Q_OBJECT
    test::EditorFixture m_editor;
    MainWindow* window() { return m_editor.window(); }
    SceneDocument* doc() { return m_editor.document(); }
    ViewportWidget* view() { return m_editor.viewport(); }
    float aspect() { return float(view()->width()) / float(view()->height()); }

    bool openModel(const std::string& path)
    {
        window()->openModel(QString::fromStdString(path));
        return QTest::qWaitFor([&] { return !window()->modelLoader()->isBusy() && window()->modelLoader()->current(); },
                               30000);
    }

private slots:
    void firstLaunchFillsMostOfTheScreen()
    {
        QVERIFY(m_editor.show()); // no size: as a first launch opens it
        const QRect available = window()->screen()->availableGeometry();
        qInfo("available %dx%d, window %dx%d, viewport %dx%d", available.width(), available.height(),
              window()->width(), window()->height(), view()->width(), view()->height());
        QVERIFY(window()->width() >= 0.8 * available.width());
        QVERIFY(window()->height() >= 0.8 * available.height());
        QVERIFY(available.contains(window()->geometry()));
        // The viewport gets the room the docks leave at their narrowest (988 of 1632 px measured once the
        // window is shown; test_editor_layout checks the 60 % after the first show).
        QVERIFY2(view()->width() >= 0.45 * window()->width(), qPrintable(QString::number(view()->width())));
        // A later launch restores the geometry the last one closed with.
        window()->resize(1100, 700);
        QVERIFY(window()->close());
        m_editor.closeWindow();
        QVERIFY(m_editor.show());
        QCOMPARE(window()->size(), QSize(1100, 700));
    }

    void defaultSceneRestsTheSphereOnTheGroundWithRoom()
    {
        QVERIFY(m_editor.waitForRenderer() && m_editor.waitForEnvironment());
        const SceneObjects& o = doc()->scene().objects;
        QVERIFY(o.showSphere && o.showPlane);
        const Box sphere = sphereBox(o.sphereTransform);
        QCOMPARE(sphere.min.y, o.planeTransform.position.y); // resting on it
        const auto r = projectedBox(doc()->scene().camera, sphere, aspect());
        QVERIFY2(r && r->x > -0.9f && r->z < 0.9f && r->y > -0.9f && r->w < 0.9f, qPrintable(rectText(r)));
        // The frame shows the ground in front of the sphere: below it the centre column shows the
        // plane, not the sky.
        const int w = 160, h = int(std::lround(160 / aspect()));
        const test::HdrFrame frame = m_editor.renderHdr(w, h);
        doc()->edit("hide plane", [](SceneDescription& s) { s.objects.showPlane = false; });
        const test::HdrFrame sky = m_editor.renderHdr(w, h);
        doc()->undoStack()->undo();
        // Rows of the centre column below the sphere's centre where the ground shows.
        int groundRows = 0;
        for (int y = h / 2; y < h; ++y)
            groundRows += glm::length(frame.at(w / 2, y) - sky.at(w / 2, y)) > 1e-3f;
        qInfo("ground in %d of the %d lower rows of the centre column", groundRows, h - h / 2);
        QVERIFY(groundRows > h / 20);
        QVERIFY(glm::length(frame.at(w / 2, 0) - sky.at(w / 2, 0)) < 1e-4f); // sky above the sphere
    }

    void openingAModelFramesItAndStagesTheScene()
    {
        const Box model{{2.0f, 0.5f, -3.0f}, {8.0f, 2.5f, 0.0f}};
        const std::string path = writeBoxGltf(m_editor.filePath("box.gltf").toStdString(), model.min, model.max);
        QVERIFY(doc()->scene().objects.showSphere);
        QVERIFY(openModel(path));
        const SceneDescription& s = doc()->scene();
        QVERIFY(!s.objects.showSphere); // hidden, waiting beside the model
        QVERIFY(s.objects.showModel);
        // The ground under the model's bounds, holding its footprint.
        QCOMPARE(s.objects.planeTransform.position.y, model.min.y);
        QVERIFY(s.objects.planeTransform.scale.x >= 3.0f * 2.5f - 1e-4f);
        QCOMPARE(s.objects.planeTransform.position.x, 5.0f);
        // Framed: the projected box inside the viewport, centred, at about 70 %; the eye outside.
        const Camera& c = s.camera;
        QVERIFY(!eyeInside(c, model));
        const auto r = projectedBox(c, model, aspect());
        QVERIFY2(r && r->x > -1.0f && r->z < 1.0f && r->y > -1.0f && r->w < 1.0f, qPrintable(rectText(r)));
        const float fill = projectedFill(c, model, aspect());
        qInfo("after open: fill %.3f, rect %s", double(fill), qPrintable(rectText(r)));
        QVERIFY2(std::abs(fill - kFrameFill) < 0.03f, qPrintable(QString::number(fill)));
        // The model is what the centre pixel shows: hiding it changes that pixel.
        const glm::vec3 withModel = m_editor.renderHdr(96, 54).centre();
        window()->objectPanel()->setShown(SceneObject::Model, false);
        const glm::vec3 without = m_editor.renderHdr(96, 54).centre();
        doc()->undoStack()->undo();
        QVERIFY2(glm::length(withModel - without) > 1e-3f, qPrintable(test::str(withModel)));

        // Move away, then F frames the visible subject at 70 % again.
        Camera away = c;
        away.distance *= 5.0f;
        away.yawDegrees += 40.0f;
        doc()->setCamera(away);
        view()->setFocus();
        QTest::keyClick(view(), Qt::Key_F);
        const float refill = projectedFill(doc()->scene().camera, model, aspect());
        qInfo("after F: fill %.3f", double(refill));
        QVERIFY2(std::abs(refill - kFrameFill) < 0.03f, qPrintable(QString::number(refill)));

        // The Sphere toggle brings the preview sphere back, beside the model on the same ground.
        QCheckBox* sphereBox = window()->objectPanel()->shownBox(SceneObject::Sphere);
        QTest::mouseClick(sphereBox, Qt::LeftButton, Qt::NoModifier, QPoint(8, sphereBox->height() / 2));
        QVERIFY(doc()->scene().objects.showSphere);
        const Box sphere = lookbench::sphereBox(doc()->scene().objects.sphereTransform);
        QVERIFY(sphere.min.x > model.max.x);
        QVERIFY(std::abs(sphere.min.y - model.min.y) < 1e-5f);
        // ... and the view frames both.
        const Box both{glm::min(model.min, sphere.min), glm::max(model.max, sphere.max)};
        const float bothFill = projectedFill(doc()->scene().camera, both, aspect());
        QVERIFY2(std::abs(bothFill - kFrameFill) < 0.03f, qPrintable(QString::number(bothFill)));
        // Undo takes it all back: the sphere hidden again, then the model gone and the stage as it was.
        doc()->undoStack()->undo();
        QVERIFY(!doc()->scene().objects.showSphere);
        doc()->undoStack()->undo(); // F: a camera entry of its own
        doc()->undoStack()->undo();
        QVERIFY(doc()->scene().objects.modelPath.empty());
        QVERIFY(doc()->scene().objects.showSphere);
        QCOMPARE(doc()->scene().objects.planeTransform, SceneObjects{}.planeTransform);
    }

    void aLongThinModelNeverPutsTheCameraInside()
    {
        // 2CylinderEngine's trouble: a model far larger than the default view, off the origin.
        const Box model{{-40.0f, 10.0f, -3.0f}, {120.0f, 16.0f, 3.0f}};
        const std::string path = writeBoxGltf(m_editor.filePath("long.gltf").toStdString(), model.min, model.max);
        QVERIFY(openModel(path));
        const Camera& c = doc()->scene().camera;
        QVERIFY(!eyeInside(c, model));
        const auto r = projectedBox(c, model, aspect());
        QVERIFY2(r && r->x > -1.0f && r->z < 1.0f && r->y > -1.0f && r->w < 1.0f, qPrintable(rectText(r)));
        QVERIFY(c.nearPlane < glm::length(cameraPosition(c) - 0.5f * (model.min + model.max)) - 80.0f);
        QCOMPARE(doc()->scene().objects.planeTransform.position.y, model.min.y);
        m_editor.undoAll();
    }
};

// The editor's GL 4.5 core format must be the default before QTEST_MAIN makes the application.
Q_CONSTRUCTOR_FUNCTION(configureSurfaceFormat)
QTEST_MAIN(EditorFramingTest)
#include "test_editor_framing.moc"
