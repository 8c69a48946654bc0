#include "editor/document/scene_document.h"

#include "editor/document/scene_edit_command.h"

#include <QHash>

namespace lookbench::editor {

SceneDocument::SceneDocument(QObject* parent) : QObject(parent)
{
    connect(&m_undo, &QUndoStack::cleanChanged, this, [this](bool clean) { emit modifiedChanged(!clean); });
}

void SceneDocument::edit(const QString& text, const std::function<void(SceneDescription&)>& change, int mergeKey)
{
    SceneDescription after = m_scene;
    change(after);
    after.camera = m_scene.camera; // edits never carry the camera: undo must not move the view
    if (differingParts(m_scene, after) == SceneParts())
        return;
    m_undo.push(new SceneEditCommand(this, m_scene, std::move(after), text, mergeKey, m_mergeSerial));
}

void SceneDocument::setCamera(const Camera& camera)
{
    if (camera == m_scene.camera)
        return;
    m_scene.camera = camera;
    emit changed(ScenePart::Camera);
}

void SceneDocument::reset(const SceneDescription& scene, const QString& materialPath)
{
    const SceneParts parts = differingParts(m_scene, scene);
    m_scene = scene;
    m_undo.clear();
    m_undo.setClean();
    ++m_mergeSerial;
    if (m_materialPath != materialPath) {
        m_materialPath = materialPath;
        emit materialPathChanged(m_materialPath);
    }
    if (parts != SceneParts())
        emit changed(parts);
}

void SceneDocument::loadMaterial(const Material& material, const QString& path)
{
    SceneDescription scene = m_scene;
    scene.material = material;
    reset(scene, path);
}

void SceneDocument::markSaved(const QString& path)
{
    m_undo.setClean();
    ++m_mergeSerial;
    if (m_materialPath != path) {
        m_materialPath = path;
        emit materialPathChanged(m_materialPath);
    }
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
}

} // namespace lookbench::editor
