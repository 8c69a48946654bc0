#pragma once
// The editor's state: the SceneDescription being edited, made of two documents saved apart: the
// *material* (its JSON file) and the *look* (environment, light, objects, display, comparison,
// options, camera: a .lookbench file). Each has its own modified flag, from its content against what
// was last opened or saved, so undoing back to the saved state is clean again. One undo history
// holds the edits of both, each entry naming its document ("Roughness (material)", "Tonemapper
// (look)"). Panels edit through edit(); the viewport and the panels listen to changed().
// Camera moves are view navigation: saved with a look but never marking either document modified.
// Each completed move (a mouse gesture, a wheel burst, F, Home) is one undo entry "Orbit camera
// (look)", so Ctrl+Z after moving the camera undoes the move, not the material edit before it.

#include "editor/document/scene_parts.h"
#include "scene/scene_description.h"

#include <QObject>
#include <QString>
#include <QUndoStack>

#include <functional>
#include <optional>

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

    // Navigation, never marking a document modified. setCamera() records nothing: a live update
    // during a gesture, or a camera a load brings.
    void setCamera(const Camera& camera);
    // A mouse gesture (press .. release) is one undo entry: begin remembers the camera, end records
    // "<text> (look)" when it moved in between.
    void beginCameraGesture();
    void endCameraGesture(const QString& text);
    bool inCameraGesture() const { return m_gestureStart.has_value(); }
    // One recorded step (a wheel notch, a key, Frame, Reset); steps with the same mergeKey > 0 in
    // quick succession (camera_move_command.h) are one entry.
    void moveCamera(const QString& text, const Camera& camera, int mergeKey = 0);

    // Starts over on `scene` with an empty history; both documents unmodified.
    void reset(const SceneDescription& scene, const QString& materialPath = {});
    // Replaces the material as a file open does: history cleared, the material unmodified, path
    // remembered (empty: an unsaved material, e.g. a copy of a built-in preset). The look keeps its state.
    void loadMaterial(const Material& material, const QString& path);
    // Replaces the look as a file open does (the material stays): history cleared, look unmodified.
    void loadLook(const SceneDescription& look, const QString& path, const QString& ocioConfigPath = {});
    // After a successful save of the material to `path`: the material is clean from here on.
    void markSaved(const QString& path);
    // After a successful save of the look to `path`.
    void markLookSaved(const QString& path);

    QString materialPath() const { return m_materialPath; }
    QString lookPath() const { return m_lookPath; }
    bool isMaterialModified() const { return !(m_scene.material == m_savedMaterial); }
    bool isLookModified() const;
    bool isModified() const { return isMaterialModified() || isLookModified(); }

    // The OCIO config file the look's display settings refer to ("" = $OCIO, else the shipped one).
    // Part of the look: saved in it, marks it modified, one undo entry "OCIO config (look)".
    QString ocioConfigPath() const { return m_ocioConfigPath; }
    void setOcioConfigPath(const QString& path);
    // The session's remembered config at start-up: not an edit, the look stays unmodified.
    void restoreOcioConfigPath(const QString& path);

    // A stable merge key for a named control (never 0 or -1).
    static int mergeKeyFor(const char* control);

signals:
    void changed(lookbench::editor::SceneParts parts);
    void modifiedChanged(bool modified);
    void materialPathChanged(const QString& path);
    void lookPathChanged(const QString& path);
    void ocioConfigPathChanged(const QString& path);

private:
    friend class SceneEditCommand;
    friend class OcioConfigCommand;
    void applyOcioConfigPath(const QString& path);
    void applySnapshot(const SceneDescription& snapshot);
    // Emits modifiedChanged when either document's flag changed since the last call.
    void refreshModified();

    SceneDescription m_scene;
    QUndoStack m_undo;
    QString m_materialPath;
    QString m_lookPath;
    Material m_savedMaterial;
    SceneDescription m_savedLook; // material and camera are not compared
    bool m_materialWasModified = false;
    bool m_lookWasModified = false;
    int m_mergeSerial = 0;
    QString m_ocioConfigPath;
    QString m_savedOcioConfigPath;
    std::optional<Camera> m_gestureStart; // the camera when the current mouse gesture began
};

} // namespace lookbench::editor
