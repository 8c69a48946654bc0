#pragma once
// The Material panel's layered lobes (docs/lobe-*.md): one collapsible section per lobe (clearcoat,
// sheen, specular, anisotropy, iridescence) with the lobe's parameters from the parameter table (MaterialParameter::lobe)
// and its texture slot where it has one. Collapsed while the lobe is off, opened when it comes on;
// every change is one undoable document edit, and the sections redraw from the document alone.

#include "editor/document/scene_parts.h"
#include "material/material.h"
#include "material/material_parameters.h"

#include <QWidget>

#include <array>
#include <vector>

class QFormLayout;
class QToolButton;

namespace lookbench::editor {

class ColorButton;
class FloatControl;
class SceneDocument;
class TextureSlotWidget;

class MaterialLobeSections : public QWidget {
    Q_OBJECT
public:
    MaterialLobeSections(SceneDocument* document, QWidget* parent = nullptr);
    // The slot widget of a lobe's texture (ClearcoatNormal and the factor textures), or nullptr.
    TextureSlotWidget* slotWidget(TextureSlot slot) const;
    // Whether `slot` belongs to a lobe section rather than the panel's Maps.
    static bool isLobeSlot(TextureSlot slot);
    // A lobe's header button (checked = expanded) and a parameter's controls, by JSON key.
    QToolButton* header(MaterialLobe lobe) const;
    // component: a range's end (0 minimum, 1 maximum: iridescenceThickness), -1 for a number.
    FloatControl* floatControl(const char* key, int component = -1) const;
    ColorButton* colourButton(const char* key) const;

signals:
    void message(const QString& text);

private:
    struct Section {
        MaterialLobe lobe;
        QToolButton* header = nullptr;
        QWidget* body = nullptr;
        bool wasOn = false;
    };
    struct Row {
        const MaterialParameter* parameter = nullptr;
        FloatControl* number = nullptr;
        ColorButton* colour = nullptr;
        double displayScale = 1.0; // shown value = stored value * scale (radians shown in degrees)
        int component = -1;        // a vec2 range's end, 0 or 1; -1 for a number or colour
    };

    void addSection(MaterialLobe lobe, const QString& title, TextureSlot slot, bool hasSlot);
    void addSlot(QFormLayout* form, TextureSlot slot);
    void addRangeRows(QFormLayout* form, const MaterialParameter& p);
    void refresh(SceneParts parts);

    SceneDocument* m_document;
    std::vector<Section> m_sections;
    std::vector<Row> m_rows;
    std::vector<TextureSlotWidget*> m_slots;
};

} // namespace lookbench::editor
