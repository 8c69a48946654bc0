#pragma once
// The HDRI's sun as the real-time frames draw it (issue 22, docs/hdri-sun.md), in plain C++: its key
// bits, its uniforms (world direction under the environment's rotation, irradiance under its
// exposure and intensity) and the orthographic frustum of its shadow map around the casters.

#include "ibl/environment_maps.h"
#include "render/gpu_uniforms.h"
#include "render/shader_key.h"
#include "scene/scene_description.h"

#include <glm/glm.hpp>

namespace lookbench::render {

constexpr unsigned kSunUniformBinding = 8;  // shaders/pbr/sun_uniforms.glsl

// `key` with USE_SUN_LIGHT where the maps carry a split sun (real-time frames only: the reference
// integrates the whole HDRI, sun included) and USE_SUN_SHADOWS where the settings ask for its shadow.
ShaderKey withSunFeatures(ShaderKey key, const EnvironmentMaps* maps, const EnvironmentSettings& settings,
                          bool referenceIbl);

// The sun's direction in the world: the environment turns by +rotationDegrees about +Y.
glm::vec3 sunWorldDirection(const SunLight& sun, const EnvironmentSettings& settings);

struct SunShadowFrustum {
    bool valid = false;
    glm::mat4 viewProjection{1.0f};
    float extent = 1.0f;     // world units across the map (both axes)
    float depthRange = 1.0f; // world units of depth [0, 1]
};

// An orthographic box along -direction enclosing the sphere (centre, radius): every shadow the casters
// throw lies in their footprint seen from the sun. Invalid for a non-positive radius.
SunShadowFrustum sunShadowFrustum(const glm::vec3& direction, const glm::vec3& centre, float radius);

// std140 mirror of SunLight in shaders/pbr/sun_uniforms.glsl.
struct SunUniforms {
    glm::vec4 direction{0.0f, 1.0f, 0.0f, 1.0f}; // xyz world toward the sun, w cos(radius)
    glm::vec4 irradiance{0.0f};                  // rgb times the environment scale, w sin(radius)
    glm::mat4 shadowViewProjection{1.0f};
    glm::vec4 shadow{0.0f};      // x 1 / map size, y uv per world unit, z tan(radius), w 1 when the map is valid
    glm::vec4 shadowDepth{0.0f}; // x depth range (world), y normal offset (world), z angular radius (radians)
};
static_assert(sizeof(SunUniforms) == 2 * 16 + 64 + 2 * 16);

SunUniforms makeSunUniforms(const SunLight& sun, const SceneDescription& scene, const SunShadowFrustum& frustum,
                            int mapSize);

} // namespace lookbench::render
