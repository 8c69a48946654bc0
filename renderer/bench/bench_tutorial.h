#pragma once
// The classic tutorial IBL pipeline's frame of scene (c), rebuilt so `lookbench bench` measures its
// cost on this machine in the same run as ours. Issue 7's frame goal is a ratio to that frame
// (at most 0.7x with the same MSAA), and on a shared machine a time taken at another hour is no
// baseline: the issue's own 56 / 160 ms were measured so.
//
// What it draws, as the tutorial does: 49 spheres of 64 x 64 segments (no frustum or back-face
// culling, the tutorial enables neither), each with shaders/bench/tutorial_pbr.frag.glsl (4 point
// lights, IBL, Reinhard, gamma 2.2, written straight into the 8-bit target), then the background
// (tutorial_background.frag.glsl), into an RGBA8 target, multisampled and resolved as a window's
// back buffer is when msaa > 1. Its maps have the tutorial's sizes and formats: 512 environment
// cube, 32^2 irradiance, 128^2 prefiltered with 5 levels, all RGB16F, and a 512^2 RG16F BRDF LUT. Only the frame is rebuilt:
// the bake is ours (the tutorial's 3.7 s bake is quoted in docs/performance.md, not re-measured).

#include "bench/bench_parts.h"

namespace lookbench::bench {

// Frame times of the tutorial frame at each size, with 1 and 4 samples, each frame paired with one
// of our `grid` (scene (c)) right after it; grid7x7OverTutorial is the median of the pairs' ratios.
nlohmann::json benchTutorialFrames(ShaderLibrary& shaders, IblBaker& baker, const HdrImage& image,
                                   std::shared_ptr<const EnvironmentMaps> env, const BenchSceneSetup& grid,
                                   const std::vector<std::pair<int, int>>& sizes, int frames);

} // namespace lookbench::bench
