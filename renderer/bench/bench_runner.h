#pragma once
// `lookbench bench`: the measurements of issue 7 as one JSON document. Needs a current GL 4.5
// context. Every time is a median with its min and max over `frames` repetitions; GPU work is timed
// with glFinish fences around it (wall clock, what a user waits for) and, for frames, with the
// renderer's GL_TIME_ELAPSED query (llvmpipe's query misses compute work, so bakes use fences only).
//
// Sections of the result (each a JSON member): machine, settings, bake, brdfLut, hdriSwitch, frames,
// shaderCompile, gpuMemory, features, invalidation, stiff, interactiveLatency, hdriSun (issue 22: the sun
// split's error in the shaded sphere and its bake time, bench/sun_split_accuracy.h).

#include <nlohmann/json.hpp>

#include <string>
#include <utility>
#include <vector>

namespace lookbench::bench {

struct BenchOptions {
    std::vector<std::pair<int, int>> sizes{{1280, 720}, {1920, 1080}}; // frame sizes for every scene
    int frames = 10;                  // timed frames per measurement, and bake / HDRI-switch repetitions
    std::vector<std::string> hdris;   // >= 1 HDRI files: the first is baked, all are switched between
    std::string workDir;              // an existing folder for generated inputs (the height map)
    std::string glRenderer, glVersion;
    // Non-empty: only these sections (of: interactiveLatency, hdriSun), with the machine and settings.
    std::vector<std::string> only;
};

// Runs everything; throws std::runtime_error (or ShaderError) naming what failed.
nlohmann::json runBench(const BenchOptions& options);

} // namespace lookbench::bench
