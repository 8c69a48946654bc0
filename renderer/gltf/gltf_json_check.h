#pragma once
// A shape check of the glTF JSON before tinygltf parses it. tinygltf silently drops top-level
// members of the wrong JSON type (a "meshes" object instead of an array loads as "no meshes"), which
// would surface later as a confusing "mesh 0 does not exist"; this names the member instead.

#include "core/json_text.h" // jsonNestingDepth

#include <string>
#include <vector>

namespace lookbench {

// Deepest nesting of arrays and objects accepted (see checkGltfJsonShape).
constexpr size_t kMaxGltfJsonDepth = 128;

// `json` is the text of a .gltf, or the JSON chunk of a .glb. Returns "" when the document's
// top-level members have the types glTF requires, else e.g. "'meshes' must be an array (it is an
// object)" or "meshes[2].primitives must be an array (it is a string)", or the nesting depth when it
// exceeds kMaxGltfJsonDepth. Syntax errors return "" (tinygltf reports those with line and column).
// Texture references of the wrong JSON type, which tinygltf drops without a word, are added to
// *warnings naming the material and the slot: "material 0 ('Red'): baseColorTexture.index must be
// an integer (it is a string); the texture is left out".
std::string checkGltfJsonShape(const char* json, size_t size, std::vector<std::string>* warnings = nullptr);

// The JSON chunk of a binary glTF, or an empty view when the header is not readable (tinygltf then
// reports why).
struct JsonChunk {
    const char* data = nullptr;
    size_t size = 0;
};
JsonChunk glbJsonChunk(const unsigned char* file, size_t size);

} // namespace lookbench
