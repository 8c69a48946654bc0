// The background's scene-linear radiance seen along a world direction: the environment cube at
// mip 0, a prefilter mip (blurred), or the solid colour, with the same rotation and 2^EV * intensity
// as the lighting. The mode is a permutation (SKY_ENVIRONMENT / SKY_BLURRED / SKY_COLOUR), not a
// uniform branch: llvmpipe runs every side of a branch, so a run-time choice paid for both cube
// lookups per pixel. Shared by the skybox and the multisample resolve, which composites the sky
// behind the samples instead of rasterising it into every one of them.
#include "scene/frame_uniforms.glsl"

layout(binding = 6) uniform samplerCube uPrefilteredMap;
layout(binding = 8) uniform samplerCube uEnvironmentMap;

// `direction` need not be normalised: a cube lookup divides by the major axis itself.
vec3 skyRadiance(vec3 direction)
{
#if defined(SKY_COLOUR)
    return uBackgroundColor.rgb;
#elif defined(USE_IBL) && defined(SKY_ENVIRONMENT)
    return textureLod(uEnvironmentMap, environmentDirection(direction), 0.0).rgb * uEnvironment.x;
#elif defined(USE_IBL) && defined(SKY_BLURRED)
    return textureLod(uPrefilteredMap, environmentDirection(direction), uEnvironment.z).rgb * uEnvironment.x;
#else
    // No environment: the environment modes show black, as the lighting does.
    return vec3(0.0);
#endif
}
