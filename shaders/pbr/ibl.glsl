// Image-based lighting from the baked maps: irradiance cube (stores E/pi), GGX-prefiltered cube
// (mip m = roughness m / (levels - 1)), BRDF LUT (s = NdotV, t = roughness). Every lookup rotates the
// world direction into the environment's frame and scales by 2^EV * intensity, as the skybox does.
#include "scene/frame_uniforms.glsl"

layout(binding = 5) uniform samplerCube uIrradianceMap;
layout(binding = 6) uniform samplerCube uPrefilteredMap;
layout(binding = 7) uniform sampler2D uBrdfLut;

vec2 brdfLut(float NdotV, float perceptualRoughness)
{
    return texture(uBrdfLut, vec2(NdotV, perceptualRoughness)).rg;
}

#ifdef USE_IBL
vec3 iblIrradiance(vec3 n)
{
    return texture(uIrradianceMap, environmentDirection(n)).rgb * uEnvironment.x;
}

// The prefiltered radiance around direction `r` for a lobe of this roughness: LOD = r (levels - 1)
// exactly, the layout the baker wrote (no bias, no cut-off).
vec3 iblPrefiltered(vec3 r, float perceptualRoughness)
{
    float lod = perceptualRoughness * uEnvironment.y;
    return textureLod(uPrefilteredMap, environmentDirection(r), lod).rgb * uEnvironment.x;
}
#endif

// Lagarde & de Rousiers 2014 (Moving Frostbite to PBR): specular occlusion from AO.
float specularOcclusionFromAo(float NdotV, float ao, float alphaRoughness)
{
    return clamp(pow(NdotV + ao, exp2(-16.0 * alphaRoughness - 1.0)) - 1.0 + ao, 0.0, 1.0);
}
