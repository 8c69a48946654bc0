#pragma once
// The look document (issue 18): everything the scene shows around a material, saved as a JSON file
// of its own (".lookbench", described in resources/schema/README.md): environment, camera, lights,
// objects and model, display and comparison settings, render options, and a reference to the
// material file. The material itself stays in its own document (material/material_json.h).
//
// In memory, paths are absolute (resolved against the folder of the file they came from); on disk
// they are written relative to the look's folder when inside it or below, else absolute.

#include "scene/scene_description.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <optional>
#include <string>

namespace lookbench {

// The newest "schemaVersion" this build reads and the one it writes.
constexpr int kLookSchemaVersion = 1;
// The "kind" every look file carries, so a material (or any other JSON) is not read as a look.
constexpr const char* kLookKind = "lookbench-look";
// The extension of look files (the editor's File menu and `lookbench FILE` go by it).
constexpr const char* kLookFileExtension = ".lookbench";

struct LookDocument {
    SceneDescription scene;      // scene.material is not part of the look: it is neither read nor written
    std::string materialPath;    // the material file shown, absolute; "" = none (the default material)
    std::string ocioConfigPath;  // the OCIO config display settings refer to; "" = $OCIO, else the shipped one
    // Every field this build does not read, at any depth, written back unchanged on save (keys inside
    // "extraLights" and "compare.otherPanes" elements stay with the element of the same index).
    nlohmann::json unknownFields = nlohmann::json::object();
    std::filesystem::path sourcePath; // the file it was loaded from; empty for a new document

    // Equal content: the scene without its material, the paths and the unknown fields.
    bool sameContent(const LookDocument& other) const;
};

// Whether `path` ends in kLookFileExtension (any case).
bool hasLookFileExtension(const std::filesystem::path& path);

// Loads `path` (through readInputFile's size cap). On failure returns nullopt and sets *error to
// "<file>: <key path>: <reason>" ("look.lookbench: camera.fovYDegrees: must be in [1, 179], got 500";
// a syntax error: "<file>: line L, column C: <reason>"). Files the look names are not opened here:
// a missing HDRI is the renderer's (or the command's) to report.
std::optional<LookDocument> loadLook(const std::filesystem::path& path, std::string* error);

// Parses JSON text as if it were the file `sourcePath` (relative paths resolve against its folder;
// errors name it).
std::optional<LookDocument> parseLook(const std::string& text, const std::filesystem::path& sourcePath,
                                      std::string* error);

// The JSON text of `document` with every key written and paths relative to `folder` when inside it
// or below (absolute otherwise).
std::string lookToJson(const LookDocument& document, const std::filesystem::path& folder);

// Saves atomically (core/atomic_file.h). A document the reader would refuse (a value outside its
// range) is not written. Returns "" or "<file>: <reason>".
std::string saveLook(const LookDocument& document, const std::filesystem::path& path);

} // namespace lookbench
