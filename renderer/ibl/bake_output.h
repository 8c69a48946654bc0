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
    // Issue 22 (BakeSettings::splitSun): the sun split off the maps, written to report.json as "sun".
    SunLight sun;
    std::string sunDescription;
};

// Whether `folder` may receive a bake: "" when it does not exist, is empty or holds only what a bake
// writes; otherwise "<folder>: <reason>". With `force`, a folder holding other files is accepted too.
std::string checkBakeFolder(const std::string& folder, bool force);

// Writes the whole set into a staging folder beside `folder`, then moves it into place: the folder
// holds the complete new set or what it held before, never a mix, and files of an earlier, deeper
// bake (prefilter_7.exr when this one has 6 mips) are gone. A folder with files a bake does not write
// is refused unless `force`, which moves the new files in beside them and removes only stale bake
// files. Returns "" or the first error ("<file>: <reason>", naming the target, never the staging
// folder).
std::string writeBakeOutput(IblBaker& baker, const EnvironmentMaps& maps, const std::vector<PassReport>& reports,
                            const BakeOutputInfo& info, const std::string& folder, bool force = false);

nlohmann::json bakeReportJson(const std::vector<PassReport>& reports, const BakeOutputInfo& info);

} // namespace lookbench
