#pragma once
// The material JSON document (schema: resources/schema/material.schema.json, described in
// resources/schema/README.md). In memory, texture paths are absolute (resolved against the folder of
// the file they came from); on disk they are written relative to the folder of the file being
// written, so a saved material can be moved together with its textures.

#include "material/material.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace lookbench {

// The newest "schemaVersion" this build reads and the one it writes. Version 2 added the layered
// lobes (clearcoat, sheen, specular) and the clearcoatNormal slot; a version 1 file is read the same
// way (its missing keys take the defaults, where every lobe is off) and saved as 2.
constexpr int kMaterialSchemaVersion = 2;

struct MissingTexture {
    TextureSlot slot = TextureSlot::BaseColor;
    std::string path;   // absolute, as kept in the material
    std::string reason; // "file not found", "is a folder, not a file", ...
};

struct MaterialDocument {
    Material material;
    // Every field this build does not read, at any depth, written back unchanged on save so a file
    // from a newer tool or with user annotations survives a round trip through this one.
    nlohmann::json unknownFields = nlohmann::json::object();
    std::filesystem::path sourcePath; // the file it was loaded from; empty for a new document
    // Filled by loadMaterial(): texture files that cannot be read (missing, a folder, a device, too
    // large), with the reason. Their paths stay in the material.
    std::vector<MissingTexture> missingTextures;

    // Equal content: material and unknown fields (not where it came from).
    bool sameContent(const MaterialDocument& other) const
    {
        return material == other.material && unknownFields == other.unknownFields;
    }
};

// The JSON name of a slot ("baseColor", "orm", "normal", "height", "emissive", "clearcoatNormal", "thickness").
const char* textureSlotName(TextureSlot slot);
std::optional<TextureSlot> textureSlotFromName(const std::string& name);
const char* colorSpaceName(TextureColorSpace space); // "srgb", "linear", "raw", "ocio"
const char* alphaModeName(AlphaMode mode);            // "opaque", "mask", "blend" (JSON alphaMode)
std::optional<AlphaMode> alphaModeFromName(const std::string& name);

// Loads `path`. On failure returns nullopt and sets *error to "<file>: <field>: <reason>" (for a
// syntax error: "<file>: line L, column C: <reason>"). Missing textures are not an error: they are
// listed in missingTextures and keep their paths.
std::optional<MaterialDocument> loadMaterial(const std::filesystem::path& path, std::string* error);

// Parses JSON text as if it were the file `sourcePath` (relative texture paths resolve against its
// folder; errors name it).
std::optional<MaterialDocument> parseMaterial(const std::string& text, const std::filesystem::path& sourcePath,
                                              std::string* error);

// The JSON text of `document` with texture paths relative to `folder` (absolute when there is no
// relative form, or when the two share nothing but the filesystem root).
std::string materialToJson(const MaterialDocument& document, const std::filesystem::path& folder);

// Called with the complete temporary file just before it is renamed over the target. Returns "" to
// go on or an error to abandon the save. Lets tests simulate a crash between write and rename.
using BeforeRenameHook = std::function<std::string(const std::filesystem::path& tempPath)>;

// Saves atomically (temporary file in the same folder, fsync, rename); on any failure the old file is
// untouched and no temporary file is left. Returns "" or "<file>: <reason>".
std::string saveMaterial(const MaterialDocument& document, const std::filesystem::path& path,
                         const BeforeRenameHook& beforeRename = {});

// The double whose shortest decimal form is `value`'s, so files say 0.002 and not
// 0.0020000000949949026; reading it back as a float gives `value` exactly.
double shortestDouble(float value);

// `path` made absolute against `folder` and lexically normalised; "" stays "".
std::string resolveTexturePath(const std::string& path, const std::filesystem::path& folder);

// "textures.normal: /path/n.png: is a folder, not a file": which slot, which file and why.
std::string describeMissingTexture(const MissingTexture& missing);

// The texture slots of `material` whose files cannot be read, with the reason (slots with an empty
// path are skipped).
std::vector<MissingTexture> findMissingTextures(const Material& material);

} // namespace lookbench
