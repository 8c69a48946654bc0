#pragma once
// What the reference mode shows over the viewport's pixels, as child widgets (no GL): a live line
// of samples, milliseconds and RMS difference, and in the difference view the heat map's colour
// scale with its numbers (the colours come from the renderer's differenceHeatColour, the function
// the difference shader's twin computes, so the bar matches the image).

#include "render/reference_renderer.h"

#include <QWidget>

class QLabel;

namespace lookbench::editor {

// "Reference  128 / 1024 spp   41.3 ms/frame   5.29 s   RMS 0.0123 (2.31 % luminance)".
QString referenceStatsText(const ReferenceStats& stats, const ReferenceSettings& settings);

// The colour bar: -range .. 0 .. +range of relative luminance error, labelled in percent.
class HeatScaleBar : public QWidget {
    Q_OBJECT
public:
    explicit HeatScaleBar(QWidget* parent = nullptr);
    void setRange(float range);
    float range() const { return m_range; }
    // The labels drawn under the bar, left to right (for the tests and the tooltip).
    QStringList tickLabels() const;
    QSize sizeHint() const override;

protected:
    void paintEvent(QPaintEvent* event) override;

private:
    float m_range = 0.25f;
};

class ReferenceOverlay : public QObject {
    Q_OBJECT
public:
    // The label and the bar are children of `viewport` and let every mouse event through to it.
    explicit ReferenceOverlay(QWidget* viewport);

    // Hidden when `active` is false; the bar only in the difference view. Places both at the
    // viewport's bottom-left corner.
    void sync(bool active, const ReferenceStats& stats, const ReferenceSettings& settings);

    QLabel* statsLabel() const { return m_stats; }
    HeatScaleBar* scaleBar() const { return m_bar; }

private:
    QWidget* m_viewport;
    QLabel* m_stats;
    HeatScaleBar* m_bar;
};

} // namespace lookbench::editor
