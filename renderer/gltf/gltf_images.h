#pragma once
// Image bytes and decoding for the glTF loader. tinygltf hands every image's encoded bytes (data URI,
// external file or buffer view) to a callback while it parses; ours only keeps the bytes, so that a
// broken image never fails the whole file, and only the images the scene uses are decoded later.

#include "gltf/model_data.h"
#include "gltf/tinygltf_include.h"

#include <map>
#include <string>
#include <vector>

namespace lookbench {

// Why external files could not be read, by the path tinygltf asked for ("file not found", "is a
// folder, not a file", ...), so an image's warning can say it once with its reason.
using ExternalFileFailures = std::map<std::string, std::string>;

struct EncodedImages {
    const tinygltf::Model* model = nullptr;     // being parsed; used to bounds-check buffer views
    std::vector<std::vector<unsigned char>> bytes; // by glTF image index; empty: none arrived
    std::vector<std::string> problems;          // by image index; why the bytes were not kept
    ExternalFileFailures fileFailures;          // external image files that could not be read
};

// Makes tinygltf read external buffers and images through core/input_file.h: a URI naming a folder,
// a FIFO or /dev/zero is refused with its reason instead of blocking or claiming "not enough memory".
// Failures are recorded in *failures (which must outlive the parse) when it is given.
void installGuardedFileReads(tinygltf::TinyGLTF& loader, ExternalFileFailures* failures = nullptr);

// The recorded reason for an image whose URI is `uri` (the path ends with it), or "".
std::string externalFileFailure(const ExternalFileFailures& failures, const std::string& uri);

// Installs the byte-keeping callback on `loader`; `images` must outlive the parse.
void installImageByteKeeper(tinygltf::TinyGLTF& loader, EncodedImages& images);

// Decodes encoded image bytes (PNG, JPEG, and whatever else OpenImageIO reads from memory) to RGBA
// at 8, 16 or 32-bit float per channel, as the file stores it. An image wider or taller than
// `maxSize` is box-reduced to fit, with a note in *notes; NaN and Inf in float data become 0, noted.
// On failure returns false and sets *error to the reason (without the image's name).
bool decodeImage(const std::vector<unsigned char>& bytes, int maxSize, ModelImage* out, std::string* error,
                 std::vector<std::string>* notes = nullptr);

} // namespace lookbench
