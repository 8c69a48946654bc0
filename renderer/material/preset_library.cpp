#include "material/preset_library.h"

#include "core/data_paths.h"

#include <algorithm>
#include <stdexcept>

namespace lookbench {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {
void sortById(std::vector<PresetEntry>& presets)
{
    std::sort(presets.begin(), presets.end(), [](const auto& a, const auto& b) { return a.id < b.id; });
}
} // namespace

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
    sortById(presets);
    if (presets.empty() && error)
        *error = root.string() + ": no generated presets (<id>/<id>.json); build the lookbench_preset_textures target";
    return presets;
}

std::vector<PresetEntry> userPresetsIn(const fs::path& root)
{
    std::vector<PresetEntry> presets;
    std::error_code ec;
    for (fs::directory_iterator it(root, ec), end; !ec && it != end; it.increment(ec)) {
        const std::string id = it->path().filename().string();
        std::error_code entryEc;
        const fs::path json = it->path() / kUserPresetFile;
        if (!id.empty() && id.front() != '.' && it->is_directory(entryEc) && fs::is_regular_file(json, entryEc))
            presets.push_back({id, json, true});
    }
    sortById(presets);
    return presets;
}

PresetMetadata presetMetadata(const MaterialDocument& document)
{
    PresetMetadata out;
    const json& fields = document.unknownFields;
    const auto metadata = fields.is_object() ? fields.find("metadata") : fields.end();
    if (metadata == fields.end() || !metadata->is_object())
        return out;
    auto text = [&](const char* key, std::string& value) {
        const auto it = metadata->find(key);
        if (it != metadata->end() && it->is_string())
            value = it->get<std::string>();
    };
    text("description", out.description);
    text("category", out.category);
    if (const auto tags = metadata->find("tags"); tags != metadata->end() && tags->is_array())
        for (const json& tag : *tags)
            if (tag.is_string() && !tag.get<std::string>().empty())
                out.tags.push_back(tag.get<std::string>());
    return out;
}

void setPresetMetadata(MaterialDocument& document, const PresetMetadata& metadata)
{
    if (!document.unknownFields.is_object())
        document.unknownFields = json::object();
    json& fields = document.unknownFields;
    json out = fields.contains("metadata") && fields["metadata"].is_object() ? fields["metadata"] : json::object();
    auto put = [&](const char* key, const std::string& value) {
        if (value.empty())
            out.erase(key);
        else
            out[key] = value;
    };
    put("description", metadata.description);
    put("category", metadata.category);
    if (metadata.tags.empty())
        out.erase("tags");
    else
        out["tags"] = metadata.tags;
    if (out.empty())
        fields.erase("metadata");
    else
        fields["metadata"] = std::move(out);
}

} // namespace lookbench
