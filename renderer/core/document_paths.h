#pragma once
// Paths inside a user's document (a material's textures, a look's HDRI, model, OCIO config and
// material): absolute in memory, resolved against the folder of the file they came from; written
// relative to the folder of the file being written, so a document moves together with its files.

#include <filesystem>
#include <string>

namespace lookbench {

// `path` made absolute against `folder` and lexically normalised; "" stays "".
std::string resolveDocumentPath(const std::string& path, const std::filesystem::path& folder);

// `path` (absolute) relative to `folder` (absolute, normalised), unless the two only share the
// filesystem root: "../../../../usr/share/x.png" helps nobody, and an absolute path survives moving
// the document alone. A relative or empty `path` is returned as it is.
std::string portablePath(const std::string& path, const std::filesystem::path& folder);

// `path` (absolute) relative to `folder` (absolute, normalised) when it lies inside that folder or
// below, else absolute: what a look writes, so a project folder moves whole and a shared library
// elsewhere (an HDRI collection) stays found when the look alone is moved. Relative or empty `path`
// is returned as it is.
std::string pathInsideOrAbsolute(const std::string& path, const std::filesystem::path& folder);

} // namespace lookbench
