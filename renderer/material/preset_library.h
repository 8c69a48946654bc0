#pragma once
// Where the built-in presets are at run time: <data>/presets/<id>/<id>.json with their generated
// textures beside them (<build>/data/presets in a build tree, share/lookbench/presets installed;
// see app/CMakeLists.txt). The source tree's resources/presets/*.json have no textures, so they are
// never what this returns.

#include <filesystem>
#include <string>
#include <vector>

namespace lookbench {

struct PresetEntry {
    std::string id;                  // folder and file stem, e.g. "cobblestone"
    std::filesystem::path jsonPath;  // <root>/<id>/<id>.json
};

// The presets, sorted by id. Empty with *error set when no generated preset folder is found.
std::vector<PresetEntry> builtInPresets(std::string* error);

} // namespace lookbench
