// The background's scene-linear radiance seen along a direction in the environment's frame
// (environmentDirection() of the world direction, which the sky's vertex shaders apply per
// vertex: a rotation is linear, so interpolating the rotated corners is exact and no pixel pays
// for it): the environment cube at mip 0, a prefilter mip (blurred), or the solid colour, times
// `environmentScale` (2^EV * intensity, as the lighting) or `colourScale`. The mode is a
// permutation (SKY_ENVIRONMENT / SKY_BLURRED / SKY_COLOUR), not a uniform branch: llvmpipe runs
// every side of a branch, so a run-time choice paid for both cube lookups per pixel. Shared by the
// skybox and the multisample resolve, which composites the sky behind the samples instead of
// rasterising it into every one of them.
#include "scene/frame_uniforms.glsl"

layout(binding = 6) uniform samplerCube uPrefilteredMap;
layout(binding = 8) uniform samplerCube uEnvironmentMap;

// `environmentFrameDirection` need not be normalised: a cube lookup divides by the major axis itself.
vec3 skyRadiance(vec3 environmentFrameDirection, float environmentScale, float colourScale)
{
#if defined(SKY_COLOUR)
    return uBackgroundColor.rgb * colourScale;
#elif defined(USE_IBL) && defined(SKY_ENVIRONMENT)
    return textureLod(uEnvironmentMap, environmentFrameDirection, 0.0).rgb * environmentScale;
#elif defined(USE_IBL) && defined(SKY_BLURRED)
    return textureLod(uPrefilteredMap, environmentFrameDirection, uEnvironment.z).rgb * environmentScale;
#else
    // No environment: the environment modes show black, as the lighting does.
    return vec3(0.0);
#endif
}
