#include "render/frame_path.h"

namespace lookbench::render {
namespace {
bool oneFastPane(const FramePathInputs& in)
{
    return in.shortcutsAllowed && in.showDisplay && in.targetHasSize && in.targetIsFrameSized && in.onePane &&
           in.displayFastPath;
}
} // namespace

bool wantsDirectDisplay(const FramePathInputs& in)
{
    // In an 8-bit target the fast path folded into the forward pass gives the display pass's picture
    // but for the HDR target's half-float rounding (at most one 8-bit step); blending and MSAA work in
    // scene-linear light, so they keep the HDR target.
    return oneFastPane(in) && !in.referenceIbl && in.samples == 1 && !in.blending;
}

FramePath chooseFramePath(const FramePathInputs& in, bool targetIsPlain)
{
    if (!in.showDisplay || !in.targetHasSize)
        return FramePath::HdrOnly;
    if (wantsDirectDisplay(in) && targetIsPlain)
        return FramePath::DirectDisplay;
    if (oneFastPane(in) && skyInResolve(in.samples, in.referenceIbl))
        return FramePath::DisplayResolve;
    return FramePath::DisplayPass;
}

} // namespace lookbench::render
