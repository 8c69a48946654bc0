#pragma once
// A material texture as glTF 2.0 wants its images: PNG or JPEG (the only core image formats), with
// normal maps in OpenGL convention. PNG and JPEG files travel byte for byte; anything else, or a
// DirectX normal map (green flipped), is re-encoded as PNG, 16-bit when the source has more than 8.

#include <filesystem>
#include <optional>
#include <string>

namespace lookbench {

struct OrmInputs; // material/orm_packing.h

struct GltfImageBytes {
    std::string bytes;     // the encoded file
    std::string extension; // ".png" or ".jpg"
    std::string mimeType;  // "image/png" or "image/jpeg"
};

// The glTF image for texture file `source`. On failure returns nullopt and sets *error to
// "<source>: <reason>".
std::optional<GltfImageBytes> gltfImageBytes(const std::filesystem::path& source, bool flipGreen, std::string* error);

// The ORM map packed with the separate roughness / metallic / occlusion maps (material/orm_packing.h)
// as a 16-bit RGB PNG. On failure returns nullopt and sets *error to "<file>: <reason>".
std::optional<GltfImageBytes> packedOrmBytes(const OrmInputs& inputs, std::string* error);

// A texture file's bytes through core/input_file.h (a folder, FIFO or oversized file is refused, not
// read). Returns "" or "<path>: <reason>".
std::string readTextureFile(const std::filesystem::path& path, std::string& bytes);

} // namespace lookbench
