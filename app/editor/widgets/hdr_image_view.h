#pragma once
// A scene-linear image shown at a view exposure, sRGB-encoded, scaled to fit the widget with its
// aspect kept (nearest texels, so a value readout matches what is seen), with the texel under the
// cursor reported as it moves. The IBL maps dock shows its maps in one; its large window in another.

#include "image/hdr_image.h"

#include <QImage>
#include <QWidget>

namespace lookbench::editor {

class HdrImageView : public QWidget {
    Q_OBJECT
public:
    explicit HdrImageView(QWidget* parent = nullptr);

    void setImage(HdrImage image);
    const HdrImage& image() const { return m_image; }
    void setExposure(double ev);
    // Where the image is drawn in widget coordinates (empty without an image).
    QRect imageRect() const;
    // The texel under widget point `p`, or (-1, -1) outside the image.
    QPoint texelAt(QPointF p) const;
    // "(x, y): r g b" of texel (x, y), "" outside the image.
    QString valueText(int x, int y) const;
    QSize sizeHint() const override { return {256, 128}; }

signals:
    void hovered(const QString& valueText);

protected:
    void paintEvent(QPaintEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void leaveEvent(QEvent* event) override;

private:
    void encode();
    HdrImage m_image; // scene-linear
    QImage m_shown;   // m_image at the exposure, sRGB-encoded
    double m_exposure = 0.0;
};

} // namespace lookbench::editor
