#pragma once
// Material dock: a slot per texture map and the factors. Every change goes through the document as
// one undoable edit; the panel redraws itself from the document, never from its own state.

#include "editor/document/scene_parts.h"
#include "material/material.h"

#include <QWidget>

#include <array>

class QCheckBox;
class QComboBox;
class QFormLayout;
class QLineEdit;

namespace lookbench::editor {

class ColorButton;
class FloatControl;
class SceneDocument;
class TextureSlotWidget;

class MaterialPanel : public QWidget {
    Q_OBJECT
public:
    MaterialPanel(SceneDocument* document, QWidget* parent = nullptr);
    TextureSlotWidget* slotWidget(TextureSlot slot) const { return m_slots[size_t(slot)]; }
    FloatControl* roughness() const { return m_roughness; }
    FloatControl* metallic() const { return m_metallic; }
    FloatControl* parallaxScale() const { return m_parallax; }
    FloatControl* normalStrength() const { return m_normalStrength; }
    ColorButton* baseColor() const { return m_baseColor; }

signals:
    void message(const QString& text); // refusals and notes, for the status bar

private:
    void refresh(SceneParts parts);
    FloatControl* addFloat(QFormLayout* form, const QString& label, const char* key, double lo, double hi,
                           int decimals, float Material::*field);

    SceneDocument* m_document;
    std::array<TextureSlotWidget*, kTextureSlotCount> m_slots{};
    QLineEdit* m_name = nullptr;
    ColorButton* m_baseColor = nullptr;
    ColorButton* m_emissive = nullptr;
    FloatControl* m_metallic = nullptr;
    FloatControl* m_roughness = nullptr;
    FloatControl* m_ao = nullptr;
    FloatControl* m_normalStrength = nullptr;
    FloatControl* m_parallax = nullptr;
    FloatControl* m_emissiveStrength = nullptr;
    FloatControl* m_ior = nullptr;
    FloatControl* m_tilingU = nullptr;
    FloatControl* m_tilingV = nullptr;
    QComboBox* m_normalConvention = nullptr;
    QCheckBox* m_parallaxShadows = nullptr;
    std::vector<std::pair<FloatControl*, float Material::*>> m_floats;
};

} // namespace lookbench::editor
