#pragma once
// The sun split judged in the shaded image (issue 22, docs/hdri-sun.md): the real-time preview sphere
// against the reference mode (which integrates the whole HDRI, sun included), as the RMS of the
// relative luminance difference over the sphere's pixels, for a dielectric and a metal at roughness
// 0.1, 0.5 and 0.9, with the default bake unsplit and split; and both bakes' times. The reference is
// accumulated as two independent halves, so its own noise is measured too (and reported).
// `lookbench bench --only hdriSun` prints the table; tests/bench/test_sun_split_accuracy.cpp bounds it.

#include "gl/shader_library.h"
#include "image/hdr_image.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace lookbench::bench {

struct SunSplitEnvironment {
    std::string name;
    HdrImage image;
};

// `sunHdri` (a HDRI with a sun, e.g. sunset.exr) under `name`, then two synthetic sun-and-sky
// environments (math/sun_sky.h, 1024 x 512) with suns of 0.5 and 3 degrees radius.
std::vector<SunSplitEnvironment> sunSplitEnvironments(const std::string& name, HdrImage sunHdri);

struct SunSplitSettings {
    int size = 64;               // the frame, square; the sphere fills about 80 % of its height
    int referenceSamples = 1024; // per pixel, in two halves
    int bakeRuns = 1;            // bakes timed per variant (the median is reported)
};

struct SunSplitRow {
    std::string environment, material;
    float roughness = 0.0f;
    double unsplit = 0.0, split = 0.0; // RMS relative luminance difference to the reference
    double referenceNoise = 0.0;       // the reference's own RMS relative noise (estimated from its halves)
    // The real-time error without the reference's noise: sqrt(rms^2 - noise^2) (the two are independent).
    double unsplitDenoised() const;
    double splitDenoised() const;
    int pixels = 0;
};

struct SunSplitEnvironmentReport {
    std::string name, sun; // describeSun()
    bool found = false;
    double bakeMsUnsplit = 0.0, bakeMsSplit = 0.0; // wall clock between glFinish fences, median
};

struct SunSplitReport {
    std::vector<SunSplitEnvironmentReport> environments;
    std::vector<SunSplitRow> rows;
};

// Needs a current GL 4.5 context.
SunSplitReport measureSunSplit(ShaderLibrary& shaders, const std::vector<SunSplitEnvironment>& environments,
                               const SunSplitSettings& settings = {});
nlohmann::json toJson(const SunSplitReport& report);

} // namespace lookbench::bench
