#pragma once
// IBL maps dock: the baked environment cube, the irradiance map, each prefilter mip (labelled with
// its roughness) and the BRDF LUT, shown as images with a view exposure, and the scene-linear value
// under the cursor. "Show large" opens the map in a resizable window of its own, at 4x the detail.

#include "image/hdr_image.h"

#include <QPointer>
#include <QWidget>

class QComboBox;
class QLabel;
class QPushButton;

namespace lookbench::editor {

class FloatControl;
class HdrImageView;
class IblMapWindow;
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
    HdrImageView* picture() const { return m_picture; }
    QPushButton* showLargeButton() const { return m_showLarge; }
    // What "Show large" does: the selected map in its window (made on first use), shown and raised.
    IblMapWindow* showLarge();
    IblMapWindow* largeWindow() const;

private:
    void showSelected();
    void refreshLarge(); // the open large window follows the selection and new bakes
    HdrImage mapImage(int kind, int width) const;
    ViewportWidget* m_viewport;
    QComboBox* m_map;
    FloatControl* m_exposure;
    HdrImageView* m_picture;
    QLabel* m_readout;
    QPushButton* m_showLarge;
    QPointer<IblMapWindow> m_large;
    HdrImage m_image; // scene-linear; for the LUT: R = scale, G = bias, B = 0
};

} // namespace lookbench::editor
