// KHR_materials_anisotropy's real-time lobe (docs/lobe-anisotropy.md), compiled only under
// MATERIAL_ANISOTROPY: the base's GGX stretched along the anisotropy direction for the lights, and
// the bent reflection vector for the environment. C++ twins: renderer/math/anisotropic_brdf.h
// (anisotropicFrame, anisotropicPunctualBrdfCosine, anisotropicBentNormal).
#include "common/anisotropic_brdf.glsl"
#include "pbr/material_uniforms.glsl"
#include "pbr/punctual.glsl"

// glTF anisotropyTexture: RG the direction in tangent space ([0, 1] -> [-1, 1]), B the strength; raw.
layout(binding = 17) uniform sampler2D uAnisotropyMap;

// The anisotropy frame and strength at this pixel. tbn: the surface's tangent frame; N: the shading
// normal (after the normal map). Without a map (uAnisotropy.w = 0) the texel is the neutral one,
// direction +T at strength 1, and the map's unit is never bound: its fetch is discarded by the select.
MaterialInfo withAnisotropy(MaterialInfo m, mat3 tbn, vec3 N, vec2 uv)
{
    vec3 texel = texture(uAnisotropyMap, slotUv(UV_ANISOTROPY, uv)).rgb;
    texel = uAnisotropy.w > 0.5 ? texel : vec3(1.0, 0.5, 1.0);
    vec2 direction = texel.rg * 2.0 - 1.0;
    float len = length(direction);
    direction = len > 1e-6 ? direction / len : vec2(1.0, 0.0); // a zero texel has no direction
    // Counter-clockwise by anisotropyRotation (uAnisotropy.yz = cos, sin).
    vec2 rotated = vec2(uAnisotropy.y * direction.x - uAnisotropy.z * direction.y,
                        uAnisotropy.z * direction.x + uAnisotropy.y * direction.y);
    vec3 T = tbn[0] * rotated.x + tbn[1] * rotated.y;
    T -= N * dot(N, T);
    float lenT = length(T);
    // A direction along N (a normal map tilted onto it, a broken tangent): any perpendicular, finite.
    T = lenT > 1e-6 ? T / lenT : normalize(abs(N.y) < 0.99 ? cross(vec3(0, 1, 0), N) : cross(vec3(1, 0, 0), N));
    m.anisotropicT = T;
    m.anisotropicB = cross(N, T);
    m.anisotropyStrength = clamp(uAnisotropy.x * texel.b, 0.0, 1.0);
    return m;
}

// The base BRDF times NdotL with the anisotropic lobe, in place of punctualBrdfCosine():
// D_aniso V_aniso F compensation + (1 - F) diffuse / pi, all times NdotL.
vec3 anisotropicPunctualBrdfCosine(MaterialInfo m, PunctualSurface s, vec3 L)
{
    float NdotL = dot(s.N, L);
    vec3 LV = L + s.V;
    vec3 H = LV * inversesqrt(max(dot(LV, LV), 1e-8)); // L = -V has no half vector; NdotL < 0 there
    float NdotV = max(s.NdotV, 1e-4);
    float cosL = max(NdotL, 0.0);
    vec2 a = anisotropicAlphas(m.alphaRoughness, m.anisotropyStrength);
    vec3 T = m.anisotropicT, B = m.anisotropicB;
    float D = distributionGgxAnisotropic(dot(s.N, H), dot(T, H), dot(B, H), a.x, a.y);
    float Vis = visibilityGgxAnisotropic(cosL, NdotV, dot(T, s.V), dot(B, s.V), dot(T, L), dot(B, L), a.x, a.y);
    float x = 1.0 - clamp(dot(s.V, H), 0.0, 1.0);
    float x2 = x * x;
    vec3 F = m.f0 + s.f90MinusF0 * (x2 * x2 * x);
#ifdef MATERIAL_IRIDESCENCE
    F = mix(F, m.iridescenceFresnel, m.iridescenceFactor); // the film (pbr/iridescence.glsl)
#endif
    vec3 diffuse = s.diffuse * cosL;
    vec3 result = F * (D * Vis * cosL * s.specularCompensation - diffuse) + diffuse;
    return NdotL > 0.0 ? result : vec3(0.0);
}

// The direction the prefiltered environment is read in (the LOD stays the base roughness's).
vec3 anisotropicReflection(MaterialInfo m, vec3 N, vec3 V)
{
    return reflect(-V, anisotropicBentNormal(N, m.anisotropicB, V, m.anisotropyStrength, m.perceptualRoughness));
}
