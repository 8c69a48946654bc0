#include "scene/camera.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace lookbench {
namespace {
constexpr float kMaxPitch = 89.0f;

glm::vec3 forwardFromTarget(const Camera& c)
{
    const float yaw = glm::radians(c.yawDegrees);
    const float pitch = glm::radians(c.pitchDegrees);
    return {std::cos(pitch) * std::sin(yaw), std::sin(pitch), std::cos(pitch) * std::cos(yaw)};
}
} // namespace

glm::vec3 cameraPosition(const Camera& c)
{
    return c.target + c.distance * forwardFromTarget(c);
}

glm::mat4 viewMatrix(const Camera& c)
{
    return glm::lookAt(cameraPosition(c), c.target, glm::vec3(0, 1, 0));
}

glm::mat4 projectionMatrix(const Camera& c, float aspect)
{
    return glm::perspective(glm::radians(c.fovYDegrees), std::max(aspect, 1e-4f), c.nearPlane, c.farPlane);
}

void orbit(Camera& c, float deltaYawDegrees, float deltaPitchDegrees)
{
    c.yawDegrees = std::fmod(c.yawDegrees + deltaYawDegrees, 360.0f);
    c.pitchDegrees = std::clamp(c.pitchDegrees + deltaPitchDegrees, -kMaxPitch, kMaxPitch);
}

void pan(Camera& c, float dx, float dy, float aspect)
{
    const glm::mat4 view = viewMatrix(c);
    const glm::vec3 right(view[0][0], view[1][0], view[2][0]);
    const glm::vec3 up(view[0][1], view[1][1], view[2][1]);
    // The visible height at the target's depth is 2 d tan(fov / 2).
    const float height = 2.0f * c.distance * std::tan(glm::radians(c.fovYDegrees) * 0.5f);
    c.target += -dx * height * aspect * right + dy * height * up;
}

void zoom(Camera& c, float factor)
{
    c.distance = std::clamp(c.distance * factor, c.nearPlane * 2.0f, c.farPlane * 0.5f);
}

void frameBounds(Camera& c, const glm::vec3& boundsMin, const glm::vec3& boundsMax, float aspect)
{
    const glm::vec3 centre = 0.5f * (boundsMin + boundsMax);
    const float radius = std::max(0.5f * glm::length(boundsMax - boundsMin), 1e-3f);
    // The sphere must fit the narrower of the two field-of-view angles.
    const float halfY = glm::radians(c.fovYDegrees) * 0.5f;
    const float halfX = std::atan(std::tan(halfY) * std::max(aspect, 1e-4f));
    const float half = std::min(halfX, halfY);
    c.target = centre;
    c.distance = 1.1f * radius / std::sin(half);
    c.nearPlane = std::max(c.distance - radius * 2.0f, c.distance * 0.01f);
    c.farPlane = std::max(c.distance + radius * 50.0f, c.nearPlane * 100.0f);
}

} // namespace lookbench
