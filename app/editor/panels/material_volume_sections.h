#pragma once
// The Material panel's Opacity and Volume sections (docs/opacity.md, docs/lobe-volume.md): alpha mode,
// opacity and the mask's cutoff; the volume's thickness with its map (G channel), attenuation colour
// and distance (infinite: no absorption). Collapsed while off (opaque; no thickness or no transmission), opened when they come
// on; every change is one undoable document edit, and the sections redraw from the document alone.

#include "editor/document/scene_parts.h"
#include "material/material.h"

#include <QWidget>

class QCheckBox;
class QComboBox;
class QLabel;
class QToolButton;

namespace lookbench::editor {

class ColorButton;
class FloatControl;
class SceneDocument;
class TextureSlotWidget;

class MaterialVolumeSections : public QWidget {
    Q_OBJECT
  public:
    explicit MaterialVolumeSections(SceneDocument* document, QWidget* parent = nullptr);

    QToolButton* opacityHeader() const { return m_opacity.header; }
    QToolButton* volumeHeader() const { return m_volume.header; }
    QComboBox* alphaMode() const { return m_alphaMode; }
    FloatControl* opacity() const { return m_opacityValue; }
    FloatControl* alphaCutoff() const { return m_cutoff; }
    FloatControl* thickness() const { return m_thickness; }
    ColorButton* attenuationColor() const { return m_attenuationColor; }
    FloatControl* attenuationDistance() const { return m_distance; }
    QCheckBox* noAbsorption() const { return m_noAbsorption; }
    // The thickness map's slot, under the thickness (as the anisotropy section shows its direction map).
    TextureSlotWidget* thicknessSlot() const { return m_thicknessSlot; }
    // Whether `slot` lives in these sections rather than the panel's Maps.
    static bool isVolumeSlot(TextureSlot slot) { return slot == TextureSlot::Thickness; }

  signals:
    void message(const QString& text); // a texture the slot refused, for the status bar

  private:
    struct Section {
        QToolButton* header = nullptr;
        QWidget* body = nullptr;
        bool wasOn = false;
    };
    Section addSection(const QString& title);
    FloatControl* addNumber(QWidget* body, const char* key);
    TextureSlotWidget* addSlot(QWidget* body, TextureSlot slot);
    void refresh(SceneParts parts);

    SceneDocument* m_document;
    Section m_opacity, m_volume;
    QComboBox* m_alphaMode = nullptr;
    FloatControl* m_opacityValue = nullptr;
    FloatControl* m_cutoff = nullptr;
    QLabel* m_cutoffLabel = nullptr;
    FloatControl* m_thickness = nullptr;
    TextureSlotWidget* m_thicknessSlot = nullptr;
    ColorButton* m_attenuationColor = nullptr;
    FloatControl* m_distance = nullptr;
    QCheckBox* m_noAbsorption = nullptr;
};

} // namespace lookbench::editor
