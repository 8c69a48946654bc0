#include "preview/preset_folder.h"

#include <algorithm>

namespace lookbench {
namespace fs = std::filesystem;

std::vector<PresetEntry> presetsInFolder(const fs::path& folder, std::string* error)
{
    auto failWith = [&](const std::string& reason) {
        if (error)
            *error = folder.string() + ": " + reason;
        return std::vector<PresetEntry>{};
    };
    std::error_code ec;
    if (!fs::is_directory(folder, ec))
        return failWith("not a folder");
    std::vector<PresetEntry> presets;
    for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
        const fs::path& path = it->path();
        std::error_code entryEc;
        if (it->is_regular_file(entryEc) && path.extension() == ".json") {
            presets.push_back({path.stem().string(), path});
        } else if (it->is_directory(entryEc)) {
            const fs::path json = path / (path.filename().string() + ".json");
            if (fs::is_regular_file(json, entryEc))
                presets.push_back({path.filename().string(), json});
        }
    }
    if (ec)
        return failWith(ec.message());
    if (presets.empty())
        return failWith("no presets (<id>.json files or <id>/<id>.json folders)");
    std::sort(presets.begin(), presets.end(), [](const auto& a, const auto& b) { return a.id < b.id; });
    for (size_t i = 1; i < presets.size(); ++i)
        if (presets[i].id == presets[i - 1].id)
            return failWith("two presets are called '" + presets[i].id + "' (" + presets[i - 1].jsonPath.string() +
                            " and " + presets[i].jsonPath.string() + ")");
    return presets;
}

} // namespace lookbench
