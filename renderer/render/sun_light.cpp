#include "render/sun_light.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

namespace lookbench::render {

ShaderKey withSunFeatures(ShaderKey key, const EnvironmentMaps* maps, const EnvironmentSettings& settings,
                          bool referenceIbl)
{
    const bool sun = !referenceIbl && maps && maps->valid() && maps->sun.present;
    key.set(ShaderFeature::UseSunLight, sun);
    key.set(ShaderFeature::UseSunShadows, sun && settings.sunShadows);
    return key;
}

glm::vec3 sunWorldDirection(const SunLight& sun, const EnvironmentSettings& settings)
{
    const glm::mat4 turn = glm::rotate(glm::mat4(1.0f), glm::radians(settings.rotationDegrees), glm::vec3(0, 1, 0));
    return glm::normalize(glm::vec3(turn * glm::vec4(sun.direction, 0.0f)));
}

SunShadowFrustum sunShadowFrustum(const glm::vec3& direction, const glm::vec3& centre, float radius)
{
    SunShadowFrustum f;
    if (!(radius > 0.0f) || !std::isfinite(radius) || !(glm::length(direction) > 0.0f))
        return f;
    const glm::vec3 L = glm::normalize(direction);
    // A margin of 2 % keeps the silhouettes off the map's border.
    const float r = radius * 1.02f;
    const glm::vec3 up = std::abs(L.y) > 0.99f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
    const glm::mat4 view = glm::lookAt(centre + L * (2.0f * r), centre, up);
    // Depth from r in front of the casters (nothing there) to r behind them; receivers farther
    // away compare at the far depth, behind every caster.
    const glm::mat4 projection = glm::ortho(-r, r, -r, r, r, 3.0f * r);
    f.valid = true;
    f.viewProjection = projection * view;
    f.extent = 2.0f * r;
    f.depthRange = 2.0f * r;
    return f;
}

SunUniforms makeSunUniforms(const SunLight& sun, const SceneDescription& scene, const SunShadowFrustum& frustum,
                            int mapSize)
{
    SunUniforms u;
    const float scale = std::exp2(scene.environment.exposureEV) * scene.environment.intensity;
    u.direction = glm::vec4(sunWorldDirection(sun, scene.environment), std::cos(sun.angularRadius));
    u.irradiance = glm::vec4(sun.irradiance * scale, std::sin(sun.angularRadius));
    u.shadowViewProjection = frustum.viewProjection;
    const float texelWorld = frustum.extent / float(std::max(mapSize, 1));
    u.shadow = glm::vec4(1.0f / float(std::max(mapSize, 1)), 1.0f / frustum.extent, std::tan(sun.angularRadius),
                         frustum.valid ? 1.0f : 0.0f);
    // Normal offset: 1.5 texels, scaled in the shader by (0.33 + sin of the light's angle).
    u.shadowDepth = glm::vec4(frustum.depthRange, 1.5f * texelWorld, sun.angularRadius, 0.0f);
    return u;
}

} // namespace lookbench::render
