#pragma once
// The editor's document: the SceneDescription being edited, its undo history and the material file
// it came from. Panels edit it (through edit()), the viewport and the panels listen to changed().
// Camera moves are view navigation: they notify but are not undoable and never mark the file modified.

#include "editor/document/scene_parts.h"
#include "scene/scene_description.h"

#include <QObject>
#include <QString>
#include <QUndoStack>

#include <functional>

namespace lookbench::editor {

class SceneEditCommand;

class SceneDocument : public QObject {
    Q_OBJECT
public:
    explicit SceneDocument(QObject* parent = nullptr);

    const SceneDescription& scene() const { return m_scene; }
    QUndoStack* undoStack() { return &m_undo; }

    // Records one undoable edit: `change` mutates a copy of the scene; nothing is recorded when it
    // changes nothing. mergeKey > 0 folds consecutive edits with the same key into one undo step until
    // endMerge() (panels call it when a slider is released or a spin box finishes editing).
    void edit(const QString& text, const std::function<void(SceneDescription&)>& change, int mergeKey = 0);
    void endMerge() { ++m_mergeSerial; }

    // Navigation: not undoable, never marks the document modified.
    void setCamera(const Camera& camera);

    // Starts over on `scene` with an empty history (a new or just-opened document).
    void reset(const SceneDescription& scene, const QString& materialPath = {});
    // Replaces the material as a file open does: history cleared, not modified, path remembered.
    void loadMaterial(const Material& material, const QString& path);
    // After a successful save to `path`: clean from here on.
    void markSaved(const QString& path);

    QString materialPath() const { return m_materialPath; }
    bool isModified() const { return !m_undo.isClean(); }

    // A stable merge key for a named control (never 0 or -1).
    static int mergeKeyFor(const char* control);

signals:
    void changed(lookbench::editor::SceneParts parts);
    void modifiedChanged(bool modified);
    void materialPathChanged(const QString& path);

private:
    friend class SceneEditCommand;
    void applySnapshot(const SceneDescription& snapshot);

    SceneDescription m_scene;
    QUndoStack m_undo;
    QString m_materialPath;
    int m_mergeSerial = 0;
};

} // namespace lookbench::editor
