#pragma once
// Smooth vertex normals for meshes that come without them (glTF primitives with no NORMAL).

#include "geometry/mesh_data.h"

namespace lookbench {

// Sets every vertex normal of an indexed triangle mesh to the normalised sum of the normals of the
// triangles that share the vertex (by index), each weighted by the triangle's area and by the angle of
// its corner at that vertex (the product of both). Angle weighting keeps a fan of many thin triangles
// on one side from outvoting a single triangle on the other; area weighting keeps small slivers of
// a coarse mesh from tilting the normal. Vertices that share a
// position but not an index stay separate (that is how files mark hard edges), so an unindexed mesh
// gets flat normals, as the glTF specification asks for.
// Vertices touched only by zero-area triangles, or by none, get +Y: never NaN.
// Only PrimitiveMode::Triangles meshes are changed; other modes are left as they are.
void computeVertexNormals(MeshData& mesh);

} // namespace lookbench
