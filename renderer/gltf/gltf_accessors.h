#pragma once
// Bounds-checked reads of glTF accessors. Every read first proves that
//   bufferView.byteOffset + bufferView.byteLength <= buffer length and
//   accessor.byteOffset + stride * (count - 1) + element size <= bufferView.byteLength
// without overflow, so no file can make the loader read outside its buffers.

#include "gltf/tinygltf_include.h"

#include <cstdint>
#include <string>
#include <vector>

namespace lookbench {

// Reads accessor `index` as `components` floats per element (normalised integers are mapped to
// [0, 1] or [-1, 1] as glTF specifies; plain integers, as KHR_mesh_quantization allows, are converted).
// The accessor's type must have exactly `components` components; `maxCount` bounds the element count.
// Returns "" on success, else the reason, e.g. "accessor 2 reads past the end of buffer view 0 (needs 48
// bytes, the view has 36)". Sparse accessors are applied on top of the base data.
std::string readFloatAccessor(const tinygltf::Model& model, int index, int components, size_t maxCount,
                              std::vector<float>* out);

// Reads an index accessor (SCALAR of unsigned byte, short or int).
std::string readIndexAccessor(const tinygltf::Model& model, int index, size_t maxCount,
                              std::vector<std::uint32_t>* out);

// Element count of accessor `index` (0 when the index is invalid).
size_t accessorCount(const tinygltf::Model& model, int index);

} // namespace lookbench
