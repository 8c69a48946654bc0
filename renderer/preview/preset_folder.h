#pragma once
// Presets outside the built-in library (`lookbench thumbnails --presets DIR`): a folder of preset
// folders laid out like the library (<id>/<id>.json) and/or loose <id>.json files.

#include "material/preset_library.h"

#include <filesystem>
#include <string>
#include <vector>

namespace lookbench {

// The presets in `folder`, sorted by id. Empty with *error ("<folder>: <reason>") when the folder
// cannot be read, holds no preset, or two presets share an id (their thumbnails would overwrite).
std::vector<PresetEntry> presetsInFolder(const std::filesystem::path& folder, std::string* error);

} // namespace lookbench
