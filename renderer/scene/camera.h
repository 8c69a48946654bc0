#pragma once
// Orbit camera math on scene_description.h's Camera: the eye sits `distance` from `target` at
// (yaw, pitch); yaw 0, pitch 0 looks from +Z toward -Z, positive pitch looks down from above.
// The editor maps mouse drags to orbit / pan / zoom and the F key to frameBounds().

#include "scene/scene_description.h"

#include <glm/glm.hpp>

namespace lookbench {

glm::vec3 cameraPosition(const Camera& c);
glm::mat4 viewMatrix(const Camera& c);
// OpenGL clip space (z in [-1, 1]); aspect = width / height of the target in device pixels.
glm::mat4 projectionMatrix(const Camera& c, float aspect);

// Turns the camera about the target; pitch stays inside (-89, 89) degrees so the view never flips.
void orbit(Camera& c, float deltaYawDegrees, float deltaPitchDegrees);
// Moves the target in the view plane; dx, dy are fractions of the viewport (1 = full width / height),
// so the point under the cursor follows the cursor at the target's depth.
void pan(Camera& c, float dx, float dy, float aspect);
// Multiplies the distance by `factor` (> 1 moves away), kept in [near * 2, far / 2].
void zoom(Camera& c, float factor);
// Aims at the centre of the box and sets the distance so its bounding sphere fills the view
// (with a 10 % margin), adjusting the near and far planes to keep depth precision.
void frameBounds(Camera& c, const glm::vec3& boundsMin, const glm::vec3& boundsMax, float aspect);

} // namespace lookbench
