#pragma once
// The sections of runBench (bench_runner.h), one file each; internal to renderer/bench.

#include "bench/bench_scenes.h"
#include "bench/bench_stats.h"
#include "gl/shader_library.h"
#include "ibl/environment_maps.h"
#include "ibl/ibl_baker.h"
#include "render/scene_renderer.h"

#include <nlohmann/json.hpp>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace lookbench::bench {

// An offscreen RGBA8 colour target the display pass ends in (what a window would show).
struct OffscreenTarget {
    OffscreenTarget(int width, int height);
    gl::Texture colour;
    gl::Framebuffer fbo;
    RenderTarget target;
};

// Wall-clock milliseconds of `work` between glFinish fences.
double fencedMs(const std::function<void()>& work);
// CPU time of the whole process so far (llvmpipe's raster threads included), ms (bench_frames.cpp).
double processCpuMs();

// bench_bake.cpp: per-pass bake times of `image` (runs repetitions), their total, the BRDF LUT.
nlohmann::json benchBake(IblBaker& baker, const HdrImage& image, int runs);
nlohmann::json benchBrdfLut(IblBaker& baker, int runs);
// New HDRI -> load, bake, first frame of the sphere scene, finished (cycling through `hdris`).
nlohmann::json benchHdriSwitch(ShaderLibrary& shaders, IblBaker& baker, const std::vector<std::string>& hdris,
                               int runs);

// bench_frames.cpp
struct FrameTiming {
    Stats wallMs, gpuMs;
    // CPU time of the whole process per frame (llvmpipe's raster threads included). On a software
    // renderer this is the work itself: it barely moves when other processes share the cores, where
    // the wall clock can double, so it is what before/after comparisons on a busy machine can use.
    Stats cpuMs;
    double firstFrameMs = 0.0;  // includes shader compilation and llvmpipe's JIT of the draw state
    int drawCalls = 0;
    int culledDraws = 0;
    double coveredFraction = 1.0; // of the frame, inside its coverage bounds (SceneRenderer)
    std::string shaderKey;
    bool directDisplay = false;  // the frames took the direct display path (SceneRenderer)
    bool displayResolved = false; // the MSAA resolve wrote their displayed picture (no display pass)
    bool finite = true;          // the last frame's HDR pixels are all finite
    float maxValue = 0.0f;       // brightest HDR channel value of the last frame
};
// Renders `setup` `frames` times (after warm-up) into a width x height target.
FrameTiming timeFrames(SceneRenderer& renderer, const BenchSceneSetup& setup, int width, int height, int frames,
                       bool checkPixels = false);
nlohmann::json toJson(const FrameTiming& t);
nlohmann::json benchFrames(ShaderLibrary& shaders, std::shared_ptr<const EnvironmentMaps> env,
                           const std::vector<BenchSceneSetup>& scenes, const std::vector<BenchScene>& kinds,
                           const std::vector<std::pair<int, int>>& sizes, int frames);
// bench_background_bake.cpp (issue 22): the ground occlusion bake of `big` on the renderer's worker
// while frames are drawn, and those frames against the ones after it.
nlohmann::json benchBackgroundBake(ShaderLibrary& shaders, std::shared_ptr<const EnvironmentMaps> env,
                                   const BenchSceneSetup& big, int width, int height);
// Two frames timed alternately, `first` then `second`, `frames` times after warm-up: a load change on
// the shared machine moves both sides of each pair. secondOverFirst is the median of the pairs' ratios.
struct PairedTiming {
    Stats firstMs, secondMs;
    double secondOverFirst = 0.0;
};
PairedTiming timePairs(const std::function<void()>& first, const std::function<void()>& second, int frames);
// Issue 7's "(a) at least 2x faster than (c)", frame for frame: each grid frame right after a
// sphere frame, so a load change on the shared machine moves both sides of a pair; gridOverSphere
// is the median of the pairs' ratios.
nlohmann::json benchSphereVsGrid(ShaderLibrary& shaders, std::shared_ptr<const EnvironmentMaps> env,
                                 const BenchSceneSetup& sphere, const BenchSceneSetup& grid,
                                 const std::vector<std::pair<int, int>>& sizes, int frames);
// What the display shortcuts save (direct display at 1 sample, the resolve writing the picture at 4):
// the sphere and the grid, each frame right after the same frame resolved into the HDR texture and
// shown from it (the images agree to one 8-bit step: tests/renderer/test_direct_display.cpp).
nlohmann::json benchDisplayPaths(ShaderLibrary& shaders, std::shared_ptr<const EnvironmentMaps> env,
                                 const std::vector<BenchSceneSetup>& scenes, const std::vector<BenchScene>& kinds,
                                 const std::vector<std::pair<int, int>>& sizes, int frames);
nlohmann::json benchFeatures(ShaderLibrary& shaders, std::shared_ptr<const EnvironmentMaps> env,
                             const std::string& workDir, int width, int height, int frames);
// Issue 22's shadow rows of the features section (bench_shadows.cpp): off and on frame for frame.
nlohmann::json benchShadowFeatures(ShaderLibrary& shaders, std::shared_ptr<const EnvironmentMaps> env, int width,
                                   int height, int frames);
// bench_sun_frames.cpp: the split sun's frame cost, with and without its shadow, against the HDRI unsplit.
nlohmann::json benchSunFrames(ShaderLibrary& shaders, const HdrImage& image, int width, int height, int frames);
nlohmann::json benchInvalidation(ShaderLibrary& shaders, std::shared_ptr<const EnvironmentMaps> env,
                                 const std::string& heightMap, int width, int height, int frames);
nlohmann::json benchStiff(ShaderLibrary& shaders, IblBaker& baker, const std::string& heightMap, int width,
                          int height, int frames);
// Compile + link time of every PBR permutation the bench scenes use, in a fresh ShaderLibrary.
nlohmann::json benchShaderCompile(const std::vector<BenchSceneSetup>& scenes,
                                  std::shared_ptr<const EnvironmentMaps> env);

// bench_latency.cpp: input to pixels at each size, full frames against the interactive resolution's.
nlohmann::json benchInteractiveLatency(ShaderLibrary& shaders, std::shared_ptr<const EnvironmentMaps> env,
                                       const std::vector<BenchSceneSetup>& scenes,
                                       const std::vector<BenchScene>& kinds,
                                       const std::vector<std::pair<int, int>>& sizes, int frames);

// bench_memory.cpp: bytes of the GL textures (every level; cube maps x 6), from GL's own sizes.
size_t textureBytes(GLuint texture, GLenum target);
nlohmann::json gpuMemory(const EnvironmentMaps& env, const std::vector<std::pair<int, int>>& sizes, int msaa,
                         const std::vector<BenchSceneSetup>& scenes);

} // namespace lookbench::bench
