#pragma once
// Error against run time for the bake's sample counts and methods (`lookbench report`): the data the
// defaults are chosen from. Each point is one configuration measured against the CPU reference.

#include "ibl/ibl_baker.h"

#include <functional>
#include <string>
#include <vector>

namespace lookbench {

struct SweepPoint {
    std::string pass;    // "prefilter", "brdf_lut", "irradiance"
    std::string method;  // "fis" (filtered importance sampling), "visible-normals", "half-vectors", "sh9", "convolution"
    long long samples = 0;
    double ms = 0.0;     // fenced GPU time of the pass (all prefilter mips together)
    double maxAbsError = 0.0;
    double rmsError = 0.0;
    double maxRelError = 0.0;
    bool isDefault = false;
};

struct SweepOptions {
    std::vector<int> prefilterSamples{16, 32, 64, 128, 256, 512, 1024, 2048, 4096};
    std::vector<int> lutSamples{16, 64, 256, 1024, 4096};
    std::vector<int> irradianceSourceSizes{8, 16, 32, 64};
    int referenceDirections = 32;
    std::function<void(const std::string&)> progress; // one line per finished point
};

std::vector<SweepPoint> sweepBakeAccuracy(IblBaker& baker, const HdrImage& image, const SweepOptions& options);

} // namespace lookbench
