#pragma once
// Where the presets are at run time. Built-in: <data>/presets/<id>/<id>.json with their generated
// textures beside them (<build>/data/presets in a build tree, share/lookbench/presets installed;
// see app/CMakeLists.txt); the source tree's resources/presets/*.json have no textures, so they are
// never what this returns. User presets (the editor's "Save as preset..."): <root>/<id>/material.json
// with textures/ and thumbnail.png beside it, in the user's data folder.
//
// What the dock shows and searches comes from the material's "metadata" object (free-form, kept by
// every save): description, category and tags (resources/schema/README.md).

#include "material/material_json.h"

#include <filesystem>
#include <string>
#include <vector>

namespace lookbench {

struct PresetEntry {
    std::string id;                  // folder and file stem, e.g. "cobblestone"
    std::filesystem::path jsonPath;  // <root>/<id>/<id>.json (user presets: <root>/<id>/material.json)
    bool user = false;               // the user's own: may be applied as the document, renamed, deleted
};

// The presets, sorted by id. Empty with *error set when no generated preset folder is found.
std::vector<PresetEntry> builtInPresets(std::string* error);

// The file name of a user preset's document inside its folder.
inline constexpr const char* kUserPresetFile = "material.json";

// The user presets under `root` (<root>/<id>/material.json), sorted by id, all with user = true.
// Folders whose name starts with '.' (a save or delete in progress) are skipped; a missing root is
// an empty library, not an error.
std::vector<PresetEntry> userPresetsIn(const std::filesystem::path& root);

// The optional "metadata" fields of a material document.
struct PresetMetadata {
    std::string description;
    std::string category;
    std::vector<std::string> tags;
    bool operator==(const PresetMetadata&) const = default;
};

// Reads metadata.description, .category and .tags (values of another type are ignored: metadata is
// free-form and never makes a material unreadable).
PresetMetadata presetMetadata(const MaterialDocument& document);
// Writes them into document.unknownFields["metadata"], keeping its other keys; empty fields are removed.
void setPresetMetadata(MaterialDocument& document, const PresetMetadata& metadata);

} // namespace lookbench
