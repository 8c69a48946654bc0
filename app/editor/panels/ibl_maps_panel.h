#pragma once
// IBL maps dock: the baked environment cube, the irradiance map, each prefilter mip (labelled with
// its roughness) and the BRDF LUT, shown as images with a view exposure, and the scene-linear value
// under the cursor.

#include "image/hdr_image.h"

#include <QWidget>

class QComboBox;
class QLabel;

namespace lookbench::editor {

class FloatControl;
class ViewportWidget;

class IblMapsPanel : public QWidget {
    Q_OBJECT
public:
    IblMapsPanel(ViewportWidget* viewport, QWidget* parent = nullptr);

    // Re-reads the maps from the viewport (after a bake) and redraws.
    void reload();
    QComboBox* mapBox() const { return m_map; }
    FloatControl* exposure() const { return m_exposure; }
    const HdrImage& shownImage() const { return m_image; }
    // The text shown for the texel at (x, y) of shownImage(), e.g. "(12, 3): 0.512 0.498 0.431".
    QString valueText(int x, int y) const;
    QString readout() const;

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    void showSelected();
    void redraw();
    ViewportWidget* m_viewport;
    QComboBox* m_map;
    FloatControl* m_exposure;
    QLabel* m_picture;
    QLabel* m_readout;
    HdrImage m_image; // scene-linear; for the LUT: R = scale, G = bias, B = 0
};

} // namespace lookbench::editor
