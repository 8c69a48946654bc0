#pragma once
// GL cube map face orientation (OpenGL 4.5 spec, table 8.19), for the CPU references.
// Face order +X, -X, +Y, -Y, +Z, -Z; (s, t) in [0, 1] with t = 0 at the face's first uploaded row.
// GLSL twin: shaders/common/cube_map.glsl (cubeFaceDirection, cubeTexelSolidAngle, same names).

#include <glm/glm.hpp>

namespace lookbench {

// Unnormalised direction through face coordinate (s, t).
glm::dvec3 cubeFaceDirection(int face, double s, double t);
// Direction through texel (x, y) centre of a size x size face, normalised.
glm::dvec3 cubeTexelDirection(int face, int x, int y, int size);
// Exact solid angle of texel (x, y) of a size x size face.
double cubeTexelSolidAngle(int x, int y, int size);
// Face and (s, t) hit by direction d.
void cubeFaceFromDirection(const glm::dvec3& d, int* face, double* s, double* t);

} // namespace lookbench
