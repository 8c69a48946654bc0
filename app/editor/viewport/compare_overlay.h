#pragma once
// What a comparison (SceneDescription::compare) adds on top of the viewport's pixels: a label per pane
// and the wipe divider, as child widgets of the viewport (no GL), plus the same labels painted onto an
// exported comparison image. Pane geometry comes from comparePanes(), the list the renderer draws.

#include "scene/scene_description.h"

#include <QObject>
#include <QRect>
#include <QString>

#include <array>
#include <vector>

class QImage;
class QLabel;
class QWidget;

namespace lookbench::editor {

// "A  reinhard  +0.0 EV" (pane letter, tonemapper or OCIO view, exposure, and a non-image view's name).
QString comparePaneLabel(const DisplaySettings& settings, int paneIndex);

// The panes of `scene` as rectangles of a width x height image with rows from the TOP (Qt's), in the
// renderer's pane order. Empty when the comparison is off.
std::vector<QRect> comparePaneRects(const SceneDescription& scene, int width, int height);

// Paints each pane's label (white text on a dark box at the pane's top-left corner) onto `image`;
// returns the boxes painted, in pane order. Nothing is painted when the comparison is off.
std::vector<QRect> paintCompareLabels(QImage& image, const SceneDescription& scene);
// The same for an A/B comparison: `a` over the left of the divider, `b` over the right.
std::vector<QRect> paintAbLabels(QImage& image, const SceneDescription& scene, const QString& a, const QString& b);

// Pixels either side of the divider that grab it for dragging (logical pixels).
constexpr int kDividerGrabPixels = 6;

class CompareOverlay : public QObject {
    Q_OBJECT
public:
    // The labels and the divider are children of `viewport` and let every mouse event through to it.
    explicit CompareOverlay(QWidget* viewport);

    // Shows, hides and places the labels and the divider for `scene` at the viewport's current size.
    void sync(const SceneDescription& scene);
    // A/B comparison (editor/viewport/ab_snapshot.h): while on, the two sides' labels (`a` left, `b`
    // right) and the divider at the wipe's position replace the panes' labels.
    void setAb(bool on, const QString& a = {}, const QString& b = {});
    bool abShown() const { return m_ab; }
    // Whether a press at `pos` (viewport logical pixels) grabs the wipe divider (or the A/B one).
    bool nearDivider(const SceneDescription& scene, QPointF pos) const;

    QLabel* label(int paneIndex) const { return m_labels[size_t(paneIndex)]; }
    QWidget* divider() const { return m_divider; }

private:
    QWidget* m_viewport;
    std::array<QLabel*, 4> m_labels{};
    QWidget* m_divider;
    bool m_ab = false;
    std::array<QString, 2> m_abText;
};

} // namespace lookbench::editor
