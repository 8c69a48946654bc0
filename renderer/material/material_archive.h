#pragma once
// A material with its textures as one self-contained unit, to hand to someone else: a folder or a
// .zip archive (libzip), both laid out as
//   material.json             the document, texture paths relative to it
//   textures/<slot>.<ext>     one copy per used slot (baseColor.png, orm.png, normal.png ...)
// Texture paths kept in unknown fields (slots of a newer schema) are written back unchanged and
// their files are not copied.

#include "material/material_json.h"

#include <filesystem>
#include <optional>
#include <string>

namespace lookbench {

inline constexpr const char* kArchiveMaterialFile = "material.json";

// Writes the folder (created if needed; existing files of the same names are replaced atomically).
// Refuses a document whose textures are missing, naming the slot. Returns "" or "<path>: <reason>".
std::string exportMaterialFolder(const MaterialDocument& document, const std::filesystem::path& folder);

// The same with the document as `jsonPath` and its textures in <its folder>/<texturesFolder>/, e.g.
// gold.json + gold_textures/baseColor.png, so several materials can share one folder.
std::string exportMaterialWithTextures(const MaterialDocument& document, const std::filesystem::path& jsonPath,
                                       const std::string& texturesFolder);
// Writes the .zip atomically (textures stored uncompressed: PNG/EXR are compressed already).
std::string exportMaterialArchive(const MaterialDocument& document, const std::filesystem::path& zipPath);

// Loads <folder>/material.json (texture paths resolve into the folder).
std::optional<MaterialDocument> importMaterialFolder(const std::filesystem::path& folder, std::string* error);

// Extracts `zipPath` into `destination` (created if needed) and loads its material.json. Entries with
// absolute paths or ".." components, and symbolic links (or any entry that is not a plain file or
// folder), are refused before anything is written; an entry found corrupt while extracting removes
// what this import had written, so a refused archive leaves the destination as it was.
std::optional<MaterialDocument> importMaterialArchive(const std::filesystem::path& zipPath,
                                                      const std::filesystem::path& destination, std::string* error);

} // namespace lookbench
