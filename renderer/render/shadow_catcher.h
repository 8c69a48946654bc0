#pragma once
// Whether a frame draws the ground as a shadow catcher (issue 22; math/shadow_catcher.h gives the
// method): the plane is shown and marked so. Its draw is then blended after the sky, so such a frame
// works in scene-linear light (no direct display) and its plane casts no shadow, as before.
// The reference mode draws the ground itself: its running mean of one estimate cannot give the ratio
// of two traced estimates (render/reference_renderer.cpp).

#include "scene/scene_description.h"

namespace lookbench::render {

inline bool drawsShadowCatcher(const SceneDescription& scene)
{
    return scene.objects.showPlane && scene.objects.shadowCatcher;
}

} // namespace lookbench::render
