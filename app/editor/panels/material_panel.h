#pragma once
// Material dock: a slot per texture map and the factors. Every change goes through the document as
// one undoable edit; the panel redraws itself from the document, never from its own state.

#include "editor/document/scene_parts.h"
#include "material/material.h"
#include "material/material_parameters.h"

#include <QWidget>

#include <array>
#include <functional>
#include <string_view>
#include <vector>

class QCheckBox;
class QComboBox;
class QFormLayout;
class QLineEdit;
class QSpinBox;

namespace lookbench::editor {

class ColorButton;
class FloatControl;
class MaterialLobeSections;
class MaterialVolumeSections;
class SceneDocument;
class TextureSlotWidget;

class MaterialPanel : public QWidget {
    Q_OBJECT
public:
    MaterialPanel(SceneDocument* document, QWidget* parent = nullptr);
    TextureSlotWidget* slotWidget(TextureSlot slot) const { return m_slots[size_t(slot)]; }
    FloatControl* roughness() const { return floatControl("roughness"); }
    FloatControl* metallic() const { return floatControl("metallic"); }
    FloatControl* parallaxScale() const { return floatControl("parallaxScale"); }
    FloatControl* normalStrength() const { return floatControl("normalStrength"); }
    ColorButton* baseColor() const;
    // The row of a number parameter (material/material_parameters.h), by JSON key; nullptr if none.
    FloatControl* floatControl(std::string_view key) const;
    // Component `component` (0 = U, 1 = V) of a two-component parameter's row.
    FloatControl* vec2Control(std::string_view key, int component) const;
    QSpinBox* integerControl(std::string_view key) const;
    ColorButton* colourControl(std::string_view key) const;
    // The layered lobes' sections (clearcoat, sheen, specular), below the factors.
    MaterialLobeSections* lobeSections() const { return m_lobes; }
    MaterialVolumeSections* volumeSections() const { return m_volumeSections; }

signals:
    void message(const QString& text); // refusals and notes, for the status bar

private:
    void refresh(SceneParts parts);
    void addRow(QFormLayout* form, const MaterialParameter& parameter);
    FloatControl* addFloat(QFormLayout* form, const QString& label, const QString& undoText, const QString& mergeKey,
                           const MaterialParameter& p, int component,
                           const std::function<void(Material&, float)>& set);

    // One parameter's widgets: a colour button, a check box, or one float control per component.
    struct Row {
        const MaterialParameter* parameter = nullptr;
        ColorButton* colour = nullptr;
        QCheckBox* check = nullptr;
        QSpinBox* integer = nullptr;
        std::array<FloatControl*, 2> floats{};
    };

    const Row* rowOf(std::string_view key) const;

    SceneDocument* m_document;
    std::array<TextureSlotWidget*, kTextureSlotCount> m_slots{};
    QLineEdit* m_name = nullptr;
    QComboBox* m_normalConvention = nullptr;
    std::vector<Row> m_rows;
    MaterialLobeSections* m_lobes = nullptr;
    MaterialVolumeSections* m_volumeSections = nullptr;
};

} // namespace lookbench::editor
