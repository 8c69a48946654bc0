#pragma once
// One glTF primitive -> MeshData: attributes read through the bounds-checked accessors, strips and
// fans turned into triangle lists, line loops and strips into line lists, indices range-checked,
// positions checked for NaN/Inf, missing normals computed and (only when asked) tangents generated.

#include "gltf/tinygltf_include.h"
#include "geometry/mesh_data.h"

#include <string>
#include <vector>

namespace lookbench {

struct PrimitiveBuildOptions {
    size_t maxVertices = size_t(1) << 26;
    size_t maxIndices = size_t(3) << 26;
    bool needsTangents = false; // the material has a normal map: keep or generate tangents
    int tangentUvSet = 0;       // the normal map's texCoord
};

// Builds `primitive` into *out. Returns "" on success, else why the primitive cannot be used (it is then
// skipped), e.g. "index 7 (at position 2) is out of range: POSITION has 3 vertices". Repairs that kept
// the primitive usable are appended to *notes (e.g. "NORMAL has 2 elements for 3 vertices; recomputed").
std::string buildPrimitive(const tinygltf::Model& model, const tinygltf::Primitive& primitive,
                           const PrimitiveBuildOptions& options, MeshData* out, std::vector<std::string>* notes);

// Index lists of the other modes as lists of the base mode. Triangles that repeat a vertex (the
// joints of stitched strips) are dropped; they have no area.
std::vector<std::uint32_t> stripToTriangles(const std::vector<std::uint32_t>& strip);
std::vector<std::uint32_t> fanToTriangles(const std::vector<std::uint32_t>& fan);
std::vector<std::uint32_t> lineStripToLines(const std::vector<std::uint32_t>& strip, bool closeLoop);

} // namespace lookbench
