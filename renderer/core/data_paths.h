#pragma once
// Finds Lookbench's data files (HDRIs, OCIO config, presets) without a source tree: first
// $LOOKBENCH_DATA_DIR, then <prefix>/share/lookbench next to the running binary's <prefix>/bin, then
// the source tree's resources/ (for a binary run from its build folder).

#include <filesystem>
#include <string>

namespace lookbench {

// The folder holding resources (it contains hdri/, ocio/, presets/ ...). Empty if none was found.
std::filesystem::path dataDirectory();

// dataDirectory() / relative; throws std::runtime_error naming every folder searched if missing.
std::filesystem::path dataFile(const std::string& relative);

// The running executable's path (/proc/self/exe).
std::filesystem::path executablePath();
// Whether `path` lies in any folder the data is read from (installed, build tree, source resources):
// what the editor must never write, such as the built-in presets.
bool isInDataFolders(const std::filesystem::path& path);

} // namespace lookbench
