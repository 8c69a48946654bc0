#include "editor/document/scene_document.h"

#include "editor/document/camera_move_command.h"
#include "editor/document/scene_edit_command.h"

#include <QDateTime>

#include <QHash>

namespace lookbench::editor {

namespace {
// The scene as the look compares it: without the material and the camera (navigation).
SceneDescription lookPart(SceneDescription scene)
{
    scene.material = Material{};
    scene.camera = Camera{};
    return scene;
}

// "Roughness (material)", "Tonemapper (look)": which document an undo entry changes.
QString entryText(const QString& text, SceneParts parts)
{
    const bool material = parts & ScenePart::Material;
    const bool look = (parts & ~SceneParts(ScenePart::Material)) != SceneParts();
    if (material && look)
        return SceneDocument::tr("%1 (material and look)").arg(text);
    return material ? SceneDocument::tr("%1 (material)").arg(text) : SceneDocument::tr("%1 (look)").arg(text);
}
} // namespace

// Changes the look's OCIO config path (the display panel loads the file and reports a broken one).
class OcioConfigCommand : public QUndoCommand {
public:
    OcioConfigCommand(SceneDocument* document, QString before, QString after)
        : QUndoCommand(SceneDocument::tr("OCIO config (look)")), m_document(document), m_before(std::move(before)),
          m_after(std::move(after))
    {
    }
    void undo() override { m_document->applyOcioConfigPath(m_before); }
    void redo() override { m_document->applyOcioConfigPath(m_after); }

private:
    SceneDocument* m_document;
    QString m_before, m_after;
};

SceneDocument::SceneDocument(QObject* parent) : QObject(parent), m_savedLook(lookPart(m_scene)) {}

bool SceneDocument::isLookModified() const
{
    return !(lookPart(m_scene) == m_savedLook) || m_ocioConfigPath != m_savedOcioConfigPath;
}

void SceneDocument::setOcioConfigPath(const QString& path)
{
    if (path != m_ocioConfigPath)
        m_undo.push(new OcioConfigCommand(this, m_ocioConfigPath, path));
}

void SceneDocument::restoreOcioConfigPath(const QString& path)
{
    m_savedOcioConfigPath = path;
    applyOcioConfigPath(path);
}

void SceneDocument::applyOcioConfigPath(const QString& path)
{
    if (path != m_ocioConfigPath) {
        m_ocioConfigPath = path;
        emit ocioConfigPathChanged(path);
    }
    refreshModified();
}

void SceneDocument::refreshModified()
{
    const bool material = isMaterialModified(), look = isLookModified();
    if (material == m_materialWasModified && look == m_lookWasModified)
        return;
    m_materialWasModified = material;
    m_lookWasModified = look;
    emit modifiedChanged(material || look);
}

void SceneDocument::edit(const QString& text, const std::function<void(SceneDescription&)>& change, int mergeKey)
{
    SceneDescription after = m_scene;
    change(after);
    after.camera = m_scene.camera; // edits never carry the camera: undo must not move the view
    const SceneParts parts = differingParts(m_scene, after);
    if (parts == SceneParts())
        return;
    m_undo.push(new SceneEditCommand(this, m_scene, std::move(after), entryText(text, parts), mergeKey, m_mergeSerial));
}

void SceneDocument::setCamera(const Camera& camera)
{
    if (camera == m_scene.camera)
        return;
    m_scene.camera = camera;
    emit changed(ScenePart::Camera);
}

void SceneDocument::beginCameraGesture()
{
    m_gestureStart = m_scene.camera;
}

void SceneDocument::endCameraGesture(const QString& text)
{
    if (!m_gestureStart)
        return;
    const Camera before = *m_gestureStart;
    m_gestureStart.reset();
    if (before == m_scene.camera)
        return; // a click without a drag
    m_undo.push(new CameraMoveCommand(this, before, m_scene.camera, entryText(text, ScenePart::Camera), 0,
                                      QDateTime::currentMSecsSinceEpoch()));
}

void SceneDocument::moveCamera(const QString& text, const Camera& camera, int mergeKey)
{
    if (camera == m_scene.camera)
        return;
    if (m_gestureStart) { // inside a gesture: part of its entry
        setCamera(camera);
        return;
    }
    m_undo.push(new CameraMoveCommand(this, m_scene.camera, camera, entryText(text, ScenePart::Camera), mergeKey,
                                      QDateTime::currentMSecsSinceEpoch()));
}

void SceneDocument::reset(const SceneDescription& scene, const QString& materialPath)
{
    const SceneParts parts = differingParts(m_scene, scene);
    m_scene = scene;
    m_savedMaterial = scene.material;
    m_savedLook = lookPart(scene);
    m_undo.clear();
    ++m_mergeSerial;
    m_gestureStart.reset(); // a gesture across a reset would undo to a camera of the old history
    if (m_materialPath != materialPath) {
        m_materialPath = materialPath;
        emit materialPathChanged(m_materialPath);
    }
    if (parts != SceneParts())
        emit changed(parts);
    refreshModified();
}

void SceneDocument::loadMaterial(const Material& material, const QString& path)
{
    const SceneDescription savedLook = m_savedLook;
    SceneDescription scene = m_scene;
    scene.material = material;
    reset(scene, path);
    m_savedLook = savedLook;
    refreshModified();
}

void SceneDocument::loadLook(const SceneDescription& look, const QString& path, const QString& ocioConfigPath)
{
    const Material savedMaterial = m_savedMaterial;
    SceneDescription scene = look;
    scene.material = m_scene.material;
    reset(scene, m_materialPath);
    m_savedMaterial = savedMaterial;
    m_savedOcioConfigPath = ocioConfigPath;
    applyOcioConfigPath(ocioConfigPath);
    if (m_lookPath != path) {
        m_lookPath = path;
        emit lookPathChanged(m_lookPath);
    }
    refreshModified();
}

void SceneDocument::markSaved(const QString& path)
{
    m_savedMaterial = m_scene.material;
    ++m_mergeSerial;
    if (m_materialPath != path) {
        m_materialPath = path;
        emit materialPathChanged(m_materialPath);
    }
    refreshModified();
}

void SceneDocument::markLookSaved(const QString& path)
{
    m_savedLook = lookPart(m_scene);
    m_savedOcioConfigPath = m_ocioConfigPath;
    ++m_mergeSerial;
    if (m_lookPath != path) {
        m_lookPath = path;
        emit lookPathChanged(m_lookPath);
    }
    refreshModified();
}

int SceneDocument::mergeKeyFor(const char* control)
{
    // Non-negative and never 0: QUndoCommand::id() == -1 means "never merge" and 0 is our "no key".
    return int(qHash(QByteArray(control)) & 0x3fffffffu) + 1;
}

void SceneDocument::applySnapshot(const SceneDescription& snapshot)
{
    SceneDescription next = snapshot;
    next.camera = m_scene.camera;
    const SceneParts parts = differingParts(m_scene, next);
    m_scene = std::move(next);
    if (parts != SceneParts())
        emit changed(parts);
    refreshModified();
}

} // namespace lookbench::editor
