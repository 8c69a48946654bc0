#pragma once
// Per-vertex tangent frames for normal mapping, equivalent to MikkTSpace (Mikkelsen 2008, the
// reference glTF asks for when a file has a normal map but no TANGENT attribute).

#include "geometry/mesh_data.h"

#include <cstddef>

namespace lookbench {

struct TangentStats {
    size_t degenerateTriangles = 0; // zero UV area or zero area: they take their neighbours' frames
    size_t splitVertices = 0;       // vertices duplicated because mirrored and unmirrored UVs meet there
    size_t fallbackVertices = 0;    // no usable UV derivative at all: an arbitrary frame around the normal
};

// Fills Vertex::tangent (xyz unit, perpendicular to the normal; w = +1 or -1 so that the bitangent is
// cross(normal, tangent.xyz) * w) for an indexed triangle mesh with normals, from UV set `uvSet`
// (0: uv0, 1: uv1) in glTF's convention (v grows downward in the image; the bitangent points to the
// image's top, matching OpenGL-convention normal maps), and sets mesh.hasTangents.
//
// As in MikkTSpace: each triangle's tangent is dP/du; per corner it is projected onto the plane of the
// vertex normal and weighted by the corner's angle (measured in that plane); corners are pooled over
// vertices with equal position, normal and UV (not only equal index), separately for triangles whose
// UV mapping preserves orientation and those that mirror it. A vertex used by both is split into two
// vertices (indices are rewritten), so the result has exactly one frame per vertex. Unlike MikkTSpace,
// pools are not further split by edge connectivity (fans that meet only at one vertex share a frame),
// which differs only at such bow-tie vertices.
// Triangles with zero UV area or zero area contribute nothing and take the frame of their vertices;
// a vertex with no usable contribution gets a fixed frame around its normal (Duff et al. 2017), so
// no output is NaN. Meshes that are not PrimitiveMode::Triangles are left unchanged.
TangentStats generateTangents(MeshData& mesh, int uvSet = 0);

// A unit vector perpendicular to unit `n`, continuous except across n.z = 0 (Duff et al. 2017,
// "Building an Orthonormal Basis, Revisited"); the fallback tangent.
glm::vec3 anyPerpendicular(const glm::vec3& n);

} // namespace lookbench
