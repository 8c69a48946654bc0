// Background modes: environment cube (mip 0), blurred (a prefilter mip), solid colour. The
// environment modes get the same rotation and 2^EV * intensity as diffuse and specular lighting.
// The mode is a permutation (SKY_ENVIRONMENT / SKY_BLURRED / SKY_COLOUR), not a uniform branch:
// llvmpipe runs every side of a branch, so a run-time choice paid for both cube lookups per pixel.
#include "scene/frame_uniforms.glsl"
#include "display/direct_display.glsl"

layout(binding = 6) uniform samplerCube uPrefilteredMap;
layout(binding = 8) uniform samplerCube uEnvironmentMap;

in vec3 vDirection; // not normalised: a cube lookup divides by the major axis itself
layout(location = 0) out vec4 outColor;

void main()
{
#if defined(SKY_COLOUR)
    vec3 color = uBackgroundColor.rgb;
#elif defined(USE_IBL) && defined(SKY_ENVIRONMENT)
    vec3 color = textureLod(uEnvironmentMap, environmentDirection(vDirection), 0.0).rgb * uEnvironment.x;
#elif defined(USE_IBL) && defined(SKY_BLURRED)
    vec3 color = textureLod(uPrefilteredMap, environmentDirection(vDirection), uEnvironment.z).rgb *
                 uEnvironment.x;
#else
    // No environment: the environment modes show black, as the lighting does.
    vec3 color = vec3(0.0);
#endif
    outColor = sceneOutput(color);
}
