#pragma once
// View-frustum culling of a draw's bounds: a box whose eight corners all lie outside one clip plane,
// or a sphere wholly on the outer side of one, cannot cover a pixel, so its draw is skipped (the 7x7
// benchmark grid shows 9 of its 49 spheres). Both tests are conservative: a volume that straddles
// two planes outside the frustum's corner may be kept; a mesh is culled if either says outside.

#include <glm/glm.hpp>

namespace lookbench {

// `clipFromLocal` = projection * view * model, GL clip space (-w <= x, y, z <= w); the box is in the
// model's local space. False when the box may be visible. Each test is a half-space of homogeneous
// clip space, so corners behind the eye (w < 0) need no special case; a non-finite corner keeps the draw.
bool boxOutsideFrustum(const glm::mat4& clipFromLocal, const glm::vec3& boxMin, const glm::vec3& boxMax);
// The same for a sphere in local space. The planes are taken in local space too (rows of
// clipFromLocal, Gribb & Hartmann 2001), so a non-uniform model scale needs no radius bound.
bool sphereOutsideFrustum(const glm::mat4& clipFromLocal, const glm::vec3& centre, float radius);

} // namespace lookbench
