#pragma once
// The one gate every file a user names goes through before a reader opens it: it must be a regular
// file (a FIFO, a device such as /dev/zero or a socket would block or never end) and no larger than
// the stated maximum for its kind. The limits are listed in docs/hostile-inputs.md.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace lookbench {

enum class InputKind {
    MaterialJson, // a material .json
    LookFile,     // a saved look (scene) file
    Hdri,         // an environment image
    Image,        // an image given to `tonemap`
    Texture,      // a material's texture
    Model,        // a .gltf or .glb
    OcioConfig,   // an OpenColorIO .ocio config
    Archive,      // a material .zip
    ColourLut,    // a LUT file an OCIO config reads
};

// Largest file accepted for each kind, in bytes.
std::uintmax_t maxInputBytes(InputKind kind);

// "a material file", "an HDRI", ... for messages.
const char* inputNoun(InputKind kind);

// "" when `path` names a regular file (links followed) of at most maxInputBytes(kind); otherwise the
// reason, without the path: "file not found", "is a folder, not a file", "is not a regular file (a
// FIFO, device or socket)", "is 5.2 GiB, more than the 4 GiB limit for an HDRI".
std::string checkInputFile(const std::filesystem::path& path, InputKind kind);

// Reads a checked file whole. The descriptor is opened non-blocking and checked again, so a FIFO put
// in its place after the check cannot block, and at most the kind's limit is read. Returns "" or the
// reason, without the path.
std::string readInputFile(const std::filesystem::path& path, InputKind kind, std::string& bytes);
std::string readInputFile(const std::filesystem::path& path, InputKind kind, std::vector<unsigned char>& bytes);

// A byte count as people read it: "512 bytes", "64 MiB", "5.2 GiB".
std::string formatBytes(std::uintmax_t bytes);

} // namespace lookbench
