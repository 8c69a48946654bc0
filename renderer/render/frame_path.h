#pragma once
// How a frame reaches its target, decided in plain C++ (tests/renderer/test_draw_list.cpp checks
// every case without GL). The shortcuts give the display pass's picture without its full-screen pass:
//   DirectDisplay   1 sample: the forward pass applies exposure, tonemapper and sRGB itself and
//                   draws into the caller's 8-bit target (no HDR target written)
//   DisplayResolve  MSAA: the resolve that composites the sky also writes the displayed picture
//   DisplayPass     the HDR frame is resolved, then the display pass draws the panes into the target
//   HdrOnly         no display: the scene-linear frame only (reference mode, HDR reads)
// Both shortcuts need one whole pane of the frame's size on the display pass's fast path.

namespace lookbench::render {

enum class FramePath { DirectDisplay, DisplayResolve, DisplayPass, HdrOnly };

struct FramePathInputs {
    bool shortcutsAllowed = true; // SceneRenderer::setDirectDisplay
    bool showDisplay = true;      // false: HDR only
    bool targetHasSize = true;    // the target is at least 1 x 1
    bool targetIsFrameSized = true;
    bool onePane = true;          // no comparison split
    bool displayFastPath = true;  // DisplayPass::isFastPath of the display settings
    bool referenceIbl = false;    // the reference mode's frames keep the skybox (their alpha marks coverage)
    int samples = 1;
    bool blending = false;        // some draw blends: it composites in scene-linear light
};

// Whether the sky is composited by the resolve instead of drawn into the samples.
inline bool skyInResolve(int samples, bool referenceIbl)
{
    return samples > 1 && !referenceIbl;
}

// Whether the frame may take DirectDisplay, given a target whose colour buffer allows it.
bool wantsDirectDisplay(const FramePathInputs& in);

// `targetIsPlain`: the target's colour buffer takes the bytes the display pass would write
// (render_targets.h plainDisplayAttachment); only asked when wantsDirectDisplay.
FramePath chooseFramePath(const FramePathInputs& in, bool targetIsPlain);

} // namespace lookbench::render
