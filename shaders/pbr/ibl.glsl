// Image-based lighting from the baked maps: irradiance cube (stores E/pi), GGX-prefiltered cube
// (mip m = roughness m / (levels - 1)), BRDF LUT (s = NdotV, t = roughness; rg = the split sum's scale
// and bias, ba = the dominant direction's mixes). Every lookup rotates the world direction into the
// environment's frame and scales by 2^EV * intensity, as the skybox does.
#include "scene/frame_uniforms.glsl"

layout(binding = 5) uniform samplerCube uIrradianceMap;
layout(binding = 6) uniform samplerCube uPrefilteredMap;
layout(binding = 7) uniform sampler2D uBrdfLut;

vec2 brdfLut(float NdotV, float perceptualRoughness)
{
    return texture(uBrdfLut, vec2(NdotV, perceptualRoughness)).rg;
}

// Where the prefiltered lookup faces: R bent toward N as far as the lobe's centroid (the prefilter
// assumed N = V = R; the horizon and N.L pull a lobe seen off-normal toward N, its Fresnel part less).
// The mix is the A and B parts' weighted by F0 A and F90 B (their luminance: one direction a pixel).
// C++ twin and the tables: math/specular_dominant_direction.h.
vec3 specularDominantDirection(vec3 N, vec3 R, float NdotV, float perceptualRoughness, vec3 f0, vec3 f90)
{
    const vec3 rec709 = vec3(0.2126, 0.7152, 0.0722);
    vec4 lut = texture(uBrdfLut, vec2(NdotV, perceptualRoughness));
    float wa = dot(f0, rec709) * lut.r, wb = dot(f90, rec709) * lut.g;
    float t = wa + wb > 1e-6 ? (wa * lut.b + wb * lut.a) / (wa + wb) : lut.b;
    return normalize(mix(R, N, t));
}

#ifdef USE_IBL
vec3 iblIrradiance(vec3 n)
{
    return texture(uIrradianceMap, environmentDirection(n)).rgb * uEnvironment.x;
}

// The prefiltered radiance around direction `r` for a lobe of this roughness. Mip m holds roughness
// m / (levels - 1); between two mips the lookup blends them by alpha^2 (r^4), not by r: a mix of two
// GGX lobes matches the one between by its squared width, so a glossy lobe reads mostly the sharper
// mip (C++ twin: prefilterLod() in math/ibl_reference.h; docs/ibl.md has the measurement).
vec3 iblPrefiltered(vec3 r, float perceptualRoughness)
{
    float x = perceptualRoughness * uEnvironment.y;
    float m = min(floor(x), max(uEnvironment.y - 1.0, 0.0));
    float x2 = x * x, m2 = m * m, n2 = (m + 1.0) * (m + 1.0);
    float lod = m + (x2 * x2 - m2 * m2) / (n2 * n2 - m2 * m2);
    return textureLod(uPrefilteredMap, environmentDirection(r), lod).rgb * uEnvironment.x;
}
#endif

// Lagarde & de Rousiers 2014 (Moving Frostbite to PBR): specular occlusion from AO.
float specularOcclusionFromAo(float NdotV, float ao, float alphaRoughness)
{
    return clamp(pow(NdotV + ao, exp2(-16.0 * alphaRoughness - 1.0)) - 1.0 + ao, 0.0, 1.0);
}
