#pragma once
// Display dock: exposure, tonemapper, encoding (sRGB / gamma / OCIO display-view-look) and the
// false-colour and clipping views; a Compare section splits the viewport into a wipe (2 panes) or a
// quad (4), pane A being the settings above and panes B..D each with its own tonemapper, exposure, view.
// The OCIO config itself is chosen in the panel too (OcioConfigChooser); its displays, views and
// looks fill the combos.

#include "editor/document/scene_parts.h"

#include <QWidget>

#include <array>
#include <memory>

class QComboBox;

namespace lookbench {
class OcioConfig;
}

namespace lookbench::editor {

class FloatControl;
class OcioConfigChooser;
class SceneDocument;

class DisplayPanel : public QWidget {
    Q_OBJECT
public:
    // `ocio` may be null (no config could be loaded): the OCIO encoding is then not offered.
    DisplayPanel(SceneDocument* document, std::shared_ptr<const OcioConfig> ocio, QWidget* parent = nullptr);

    QComboBox* tonemapperBox() const { return m_tonemapper; }
    QComboBox* encodingBox() const { return m_encoding; }
    QComboBox* viewModeBox() const { return m_viewMode; }
    QComboBox* ocioDisplayBox() const { return m_ocioDisplay; }
    QComboBox* ocioViewBox() const { return m_ocioView; }
    QComboBox* ocioLookBox() const { return m_ocioLook; }
    OcioConfigChooser* ocioChooser() const { return m_chooser; }
    // The config the combos list and the viewport should use (null: none could be loaded).
    std::shared_ptr<const OcioConfig> ocioConfig() const { return m_ocio; }
    FloatControl* exposure() const { return m_exposure; }
    QComboBox* compareModeBox() const { return m_compareMode; }
    FloatControl* compareDivider() const { return m_compareDivider; }
    // Controls of comparison pane `pane` = 1..3 (B..D; pane 0 is the main settings above).
    QComboBox* compareTonemapperBox(int pane) const { return m_panes[size_t(pane - 1)].tonemapper; }
    FloatControl* compareExposure(int pane) const { return m_panes[size_t(pane - 1)].exposure; }
    QComboBox* compareViewBox(int pane) const { return m_panes[size_t(pane - 1)].view; }

signals:
    void ocioConfigChanged(std::shared_ptr<const lookbench::OcioConfig> config);

private:
    void refresh(SceneParts parts);
    void fillOcioLists(); // displays, looks and the encoding's OCIO entry, from m_ocio
    void fillOcioViews(const std::string& display);
    QWidget* buildCompareSection();
    void refreshCompare();
    struct PaneControls {
        QComboBox* tonemapper = nullptr;
        FloatControl* exposure = nullptr;
        QComboBox* view = nullptr;
        QWidget* row = nullptr;
    };
    SceneDocument* m_document;
    std::shared_ptr<const OcioConfig> m_ocio;
    FloatControl* m_exposure;
    QComboBox* m_tonemapper;
    FloatControl* m_whitePoint;
    QComboBox* m_encoding;
    FloatControl* m_gamma;
    QComboBox* m_ocioDisplay;
    QComboBox* m_ocioView;
    QComboBox* m_ocioLook;
    QComboBox* m_viewMode;
    OcioConfigChooser* m_chooser;
    QComboBox* m_compareMode = nullptr;
    FloatControl* m_compareDivider = nullptr;
    std::array<PaneControls, 3> m_panes{};
};

} // namespace lookbench::editor
