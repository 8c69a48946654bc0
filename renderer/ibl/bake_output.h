#pragma once
// Writes a bake to a folder as CONVENTIONS.md specifies: irradiance.exr, prefilter_<m>.exr per mip
// (lat-long, roughness in the metadata), brdf_lut.exr (R = scale, G = bias, B = 0, top row roughest)
// and report.json (per pass: name, resolution, samples, GPU ms, max abs / RMS error).

#include "ibl/ibl_baker.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace lookbench {

struct BakeOutputInfo {
    std::string hdriPath;
    HdrLoadReport load;
    BakeSettings settings;
    std::string glRenderer;
};

// Returns "" or the first error ("<file>: <reason>"). Every file is written atomically.
std::string writeBakeOutput(IblBaker& baker, const EnvironmentMaps& maps, const std::vector<PassReport>& reports,
                            const BakeOutputInfo& info, const std::string& folder);

nlohmann::json bakeReportJson(const std::vector<PassReport>& reports, const BakeOutputInfo& info);

} // namespace lookbench
