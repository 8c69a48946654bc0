#pragma once
// Transform (position, XYZ Euler degrees, scale) -> matrices. The rotation applies Z first, then Y,
// then X (M = T * Rx * Ry * Rz * S), the order the editor's gizmo and the JSON scene files assume.

#include "scene/scene_description.h"

#include <glm/glm.hpp>

namespace lookbench {

glm::mat4 toMatrix(const Transform& t);
// Inverse-transpose of the upper 3x3, for normals under non-uniform scale.
glm::mat3 normalMatrix(const glm::mat4& model);

} // namespace lookbench
