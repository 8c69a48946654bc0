#pragma once
// The frame UBO of a scene (plain C++): camera, environment, lights. The display scales
// (FrameUniforms::display, sky) are the frame path's to set.

#include "render/gpu_uniforms.h"
#include "render/tiled_render.h"
#include "scene/scene_description.h"

namespace lookbench::render {

// `prefilterLevels`: the baked environment's prefiltered mip count (1 without an environment).
// `window`: the tile of a larger image this frame is (render/tiled_render.h); the whole view by default.
FrameUniforms makeFrameUniforms(const SceneDescription& scene, int prefilterLevels, int width, int height,
                                const ViewWindow& window = {});

} // namespace lookbench::render
