#pragma once
// Object dock: which of sphere / plane / model are shown, the model file, and the position,
// rotation and scale of the object chosen in the list.

#include "editor/document/scene_parts.h"

#include <QWidget>

class QCheckBox;
class QComboBox;
class QLabel;
class QProgressBar;
class QPushButton;

namespace lookbench::editor {

class SceneDocument;
class Vec3Control;

enum class SceneObject { Sphere, Plane, Model };

class ObjectPanel : public QWidget {
    Q_OBJECT
public:
    ObjectPanel(SceneDocument* document, QWidget* parent = nullptr);

    void setShown(SceneObject object, bool shown);   // undoable, as the check boxes do
    void selectObject(SceneObject object);           // which transform the editors show
    SceneObject selectedObject() const;
    void showModelProgress(const QString& text, int percent); // percent < 0: finished
    QCheckBox* shownBox(SceneObject object) const;
    QCheckBox* shadowCatcherBox() const { return m_shadowCatcher; }
    Vec3Control* position() const { return m_position; }
    Vec3Control* rotation() const { return m_rotation; }
    Vec3Control* scale() const { return m_scale; }

signals:
    void openModelRequested();
    void cancelModelRequested();
    void shownToggled(lookbench::editor::SceneObject object, bool shown); // by the user, at a check box

private:
    void refresh(SceneParts parts);
    void editTransform(const QString& text, const char* key, int component, const glm::vec3& value);
    SceneDocument* m_document;
    QCheckBox* m_sphere;
    QCheckBox* m_plane;
    QCheckBox* m_shadowCatcher; // the plane shows only shadows (SceneObjects::shadowCatcher)
    QCheckBox* m_model;
    QCheckBox* m_applyMaterial;
    QLabel* m_modelName;
    QComboBox* m_selected;
    Vec3Control* m_position;
    Vec3Control* m_rotation;
    Vec3Control* m_scale;
    QProgressBar* m_progress;
    QPushButton* m_cancel;
};

} // namespace lookbench::editor
