#include "render/shadow_frustum.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace lookbench::render {
namespace {
// Texels of normal offset at grazing light (scaled by sin of the light's angle in the shader).
constexpr float kNormalOffsetTexels = 1.5f;
} // namespace

ShadowFrustum pointShadowFrustum(const glm::vec3& light, const glm::vec3& casterCentre, float casterRadius)
{
    ShadowFrustum f;
    const glm::vec3 toCentre = casterCentre - light;
    const float distance = glm::length(toCentre);
    if (!(casterRadius > 0.0f) || !std::isfinite(distance) || distance <= casterRadius * 1.02f)
        return f;
    // The cone that touches the sphere, with a 2 % margin so the silhouette stays inside the map.
    const float sinHalf = std::min(casterRadius * 1.02f / distance, 0.999f);
    f.tanHalfFov = sinHalf / std::sqrt(1.0f - sinHalf * sinHalf);
    f.nearPlane = std::max(distance - casterRadius * 1.02f, distance * 1e-3f);
    f.farPlane = distance + casterRadius * 1.02f;
    const glm::vec3 dir = toCentre / distance;
    const glm::vec3 up = std::abs(dir.y) > 0.99f ? glm::vec3(1.0f, 0.0f, 0.0f) : glm::vec3(0.0f, 1.0f, 0.0f);
    f.view = glm::lookAt(light, casterCentre, up);
    const glm::mat4 projection = glm::perspective(2.0f * std::atan(f.tanHalfFov), 1.0f, f.nearPlane, f.farPlane);
    f.viewProjection = projection * f.view;
    f.valid = true;
    return f;
}

ShadowUniforms shadowUniforms(const ShadowFrustum& frustum, float lightRadius, int mapSize)
{
    ShadowUniforms u;
    u.viewProjection = frustum.viewProjection;
    u.frustum = glm::vec4(frustum.nearPlane, frustum.farPlane, std::max(lightRadius, 0.0f), frustum.valid ? 1.0f : 0.0f);
    u.map = glm::vec4(1.0f / float(std::max(mapSize, 1)), frustum.tanHalfFov, kNormalOffsetTexels, 0.0f);
    return u;
}

} // namespace lookbench::render
