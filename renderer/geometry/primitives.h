#pragma once
// Built-in meshes in the shared vertex layout (geometry/mesh_data.h). Texture rows are uploaded top row
// first, so v = 0 is the top of an image; every tangent frame here has the bitangent
// B = cross(N, T) * w pointing toward the image's top (decreasing v), the glTF / MikkTSpace frame an
// OpenGL-convention normal map (+Y green up) expects.

#include "geometry/mesh_data.h"

namespace lookbench {

// Unit-radius-scaled UV sphere: u runs once around the +Y axis (u = 0 faces +Z, increasing toward
// +X), v runs from the north pole (v = 0) to the south pole. Tangents are analytic (dP/du),
// including at the poles, where each column of the seam keeps its own meridian's tangent.
MeshData makeUvSphere(float radius, int segments, int rings);

// A 1 x 1 plane in XZ at y = 0 facing +Y, centred on the origin, split into `cells` x `cells` quads;
// uv covers [0, uvRepeat] over the plane (v grows toward +Z, i.e. toward the default camera).
MeshData makeGroundPlane(int cells, float uvRepeat);

// Unit cube of positions only (inward facing, 36 indices) for the skybox.
MeshData makeSkyboxCube();

} // namespace lookbench
