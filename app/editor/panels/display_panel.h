#pragma once
// Display dock: exposure, tonemapper, encoding (sRGB / gamma / OCIO display-view-look) and the
// false-colour and clipping views.

#include "editor/document/scene_parts.h"

#include <QWidget>

#include <memory>

class QComboBox;

namespace lookbench {
class OcioConfig;
}

namespace lookbench::editor {

class FloatControl;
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
    FloatControl* exposure() const { return m_exposure; }

private:
    void refresh(SceneParts parts);
    void fillOcioViews(const std::string& display);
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
};

} // namespace lookbench::editor
