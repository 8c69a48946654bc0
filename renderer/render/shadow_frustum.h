#pragma once
// Where the point light's shadow map looks (issue 22), decided in plain C++.
//
// One perspective map, not a cube: a point can only be shadowed if its segment to the light crosses
// a shadow caster, so a frustum from the light that encloses the casters' bounding sphere sees every
// shadow there is, at full resolution on the casters, for one depth pass instead of six (each costs
// a software GPU a full raster of the casters). Receivers beyond the far plane are behind every
// caster (their depth is clamped to it), receivers outside the frustum are lit. The ground plane is
// a receiver only: with the light above it, it shadows nothing the view shows. The one case a cube
// map would cover and this does not: the light inside the casters' bounding sphere, where the map
// is off (ShadowFrustum::valid false) and the light casts no shadow.

#include <glm/glm.hpp>

namespace lookbench::render {

struct ShadowFrustum {
    bool valid = false;
    glm::mat4 view{1.0f};
    glm::mat4 viewProjection{1.0f};
    float nearPlane = 0.1f, farPlane = 1.0f;
    float tanHalfFov = 1.0f; // the map spans 2 tanHalfFov d world units at distance d from the light
};

// The frustum from `light` around the sphere (casterCentre, casterRadius); invalid when the light is
// inside it (or within 2 % of its surface) or the radius is not positive.
ShadowFrustum pointShadowFrustum(const glm::vec3& light, const glm::vec3& casterCentre, float casterRadius);

// std140 mirror of PointShadow in shaders/pbr/shadows.glsl (UBO binding 5).
struct ShadowUniforms {
    glm::mat4 viewProjection{1.0f};
    glm::vec4 frustum{0.0f}; // x near, y far, z light radius (world), w 1 when the map is valid
    glm::vec4 map{0.0f};     // x 1 / map size, y tanHalfFov, z normal offset in texels, w -
};
static_assert(sizeof(ShadowUniforms) == 64 + 2 * 16);

ShadowUniforms shadowUniforms(const ShadowFrustum& frustum, float lightRadius, int mapSize);

} // namespace lookbench::render
