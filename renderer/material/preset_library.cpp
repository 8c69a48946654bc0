#include "material/preset_library.h"

#include "core/data_paths.h"

#include <algorithm>
#include <stdexcept>

namespace lookbench {
namespace fs = std::filesystem;

std::vector<PresetEntry> builtInPresets(std::string* error)
{
    fs::path root;
    try {
        root = dataFile("presets");
    } catch (const std::exception& e) {
        if (error)
            *error = e.what();
        return {};
    }
    std::vector<PresetEntry> presets;
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(root, ec)) {
        const std::string id = entry.path().filename().string();
        const fs::path json = entry.path() / (id + ".json");
        if (entry.is_directory(ec) && fs::is_regular_file(json, ec))
            presets.push_back({id, json});
    }
    std::sort(presets.begin(), presets.end(), [](const auto& a, const auto& b) { return a.id < b.id; });
    if (presets.empty() && error)
        *error = root.string() + ": no generated presets (<id>/<id>.json); build the lookbench_preset_textures target";
    return presets;
}

} // namespace lookbench
