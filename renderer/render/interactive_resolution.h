#pragma once
// Fluid interaction on a software GPU: while input keeps changing the scene (a slider dragged, the
// camera orbited), a frame that would take longer than the budget is drawn at a reduced resolution
// and stretched to the viewport; when input stops, one full-resolution frame follows, then nothing.
// The scale comes from the last full frame's measured time: frame time grows with pixel count, so
// a linear scale of sqrt(budget / time) brings the frame inside the budget. The policy is plain
// logic (the viewport measures, this decides); renderReducedFrame() draws such a frame, for the
// editor and for the bench's latency case (`lookbench bench`, section interactiveLatency).

#include "render/scene_renderer.h"

namespace lookbench::render {

class InteractiveResolution {
public:
    // Below 30 frames a second a drag stops feeling attached to the cursor.
    static constexpr double kDefaultBudgetMs = 33.0;
    // Below a quarter of the resolution the picture is too coarse to judge a look by.
    static constexpr double kMinScale = 0.25;
    // How long after the last input the interaction counts as over (the full frame follows then),
    // plus the last frame's time (the editor adds it: input queues up while a slow frame draws).
    static constexpr int kSettleMs = 150;

    void setBudgetMs(double ms) { m_budgetMs = ms; }
    double budgetMs() const { return m_budgetMs; }

    // Records a measured full-resolution frame (ms from its start to its pixels finished).
    void recordFullFrame(double ms) { m_lastFullMs = ms; }
    // Records a measured reduced frame at `scale`: predicts the full frame's time from it.
    void recordReducedFrame(double ms, double scale);
    double lastFullFrameMs() const { return m_lastFullMs; }

    // The linear scale for the next frame: 1 when not interacting or when a full frame fits the
    // budget, else sqrt(budget / last full frame time) in [kMinScale, 1), rounded down to a 1/16
    // step so the reduced size changes rarely (each change reallocates the renderer's targets).
    double scaleFor(bool interacting) const;

private:
    double m_budgetMs = kDefaultBudgetMs;
    double m_lastFullMs = 0.0;
};

// The frame at linear `scale` (< 1) of `target`: the scene-linear frame at that size, stretched over
// the target (bilinear) by the display pass, panes included. Returns the HDR frame's size.
void renderReducedFrame(SceneRenderer& renderer, const SceneDescription& scene, const RenderTarget& target,
                        double scale, int* hdrWidth, int* hdrHeight);

} // namespace lookbench::render
