#pragma once
// Light dock: the one point light's switch, colour, intensity and position. The viewport's light
// gizmo drag edits the same position through the document.

#include "editor/document/scene_parts.h"

#include <QWidget>

class QCheckBox;
class QFormLayout;

namespace lookbench::editor {

class ColorButton;
class FloatControl;
class SceneDocument;
class Vec3Control;

class LightPanel : public QWidget {
    Q_OBJECT
public:
    LightPanel(SceneDocument* document, QWidget* parent = nullptr);
    QCheckBox* enabledBox() const { return m_enabled; }
    ColorButton* color() const { return m_color; }
    FloatControl* intensity() const { return m_intensity; }
    Vec3Control* position() const { return m_position; }
    QCheckBox* shadowsBox() const { return m_shadows; }
    FloatControl* lightSize() const { return m_size; }
    QCheckBox* contactOcclusionBox() const { return m_contact; }

private:
    void refresh(SceneParts parts);
    SceneDocument* m_document;
    QCheckBox* m_enabled;
    ColorButton* m_color;
    FloatControl* m_intensity;
    Vec3Control* m_position;
    // Issue 22: real-time shadows and the light's radius (their soft edges).
    QCheckBox* m_shadows;
    FloatControl* m_size;
    QCheckBox* m_contact; // the sphere occludes the environment around it (RenderOptions::contactOcclusion)
    void addShadowControls(QFormLayout* form);
};

} // namespace lookbench::editor
