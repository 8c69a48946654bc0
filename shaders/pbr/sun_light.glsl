// The HDRI's sun split off the environment (issue 22, USE_SUN_LIGHT): a directional light of angular
// radius r and irradiance E. Diffuse from the disc's centre; specular from a representative point
// (toward the disc's direction nearest the mirror direction, Karis 2013; Filament's sun), moved from
// the centre by t = sin^2 r / (sin^2 r + (4 alpha)^2) * clamp(1 - (phi - r) / (4 alpha), 0, 1) (a wide
// lobe, or a narrow lobe's tail far from the disc, sees it from its centre; phi: the angle between R
// and L), with GGX's peak renormalised so the highlight keeps the disc's energy. The BRDF is the reference mode's
// (image-based k = alpha / 2, F with F90, diffuse times 1 - F(VdotH)): the sun is part of the
// environment the reference integrates. C++ twin and its error against the disc integral:
// renderer/math/sun_shading.h (tests/math/test_sun_shading.cpp).
#include "common/brdf.glsl"
#include "common/layered_brdf.glsl"
#include "pbr/sun_uniforms.glsl"

vec3 sunRepresentativeDirection(vec3 L, vec3 R, float cosRadius, float sinRadius)
{
    float LdotR = dot(L, R);
    vec3 s = R - LdotR * L;
    vec3 t = s * inversesqrt(max(dot(s, s), 1e-24));
    return LdotR >= cosRadius ? R : normalize(L * cosRadius + t * sinRadius);
}

float sunSpecularSpread(float alpha, float radius, float sinRadius, float cosRL)
{
    float s2 = sinRadius * sinRadius;
    float width = s2 / max(s2 + 16.0 * alpha * alpha, 1e-30);
    float beyond = acos(clamp(cosRL, -1.0, 1.0)) - radius;
    return width * clamp(1.0 - beyond / max(4.0 * alpha, 1e-12), 0.0, 1.0);
}

// The highlight keeps the disc's energy: renderer/math/sun_shading.h has the derivation.
float sunSpecularNormalisation(float alpha, float sinRadius, float spread, float VdotH)
{
    float r = sinRadius * pow(clamp(VdotH, 1e-4, 1.0), -0.35), a = max(alpha, 1e-12);
    float t = spread, S = (1.0 - t) * r / (2.0 * a);
    float inside = r * r / (4.0 * a * a + (1.0 - t) * (1.0 - t) * r * r);
    float tail = 0.5 * (t * r / a) * (0.5 * PI - atan(S) - S / (1.0 + S * S));
    return 1.0 / (inside + tail + 1.0 / (1.0 + S * S));
}

// Reflected radiance from the sun (before its shadow), world space: E f (N.L) as sunLightBrdfCosine.
vec3 sunLightBrdfCosine(MaterialInfo m, vec3 N, vec3 V, float NdotV, vec3 specularCompensation)
{
    vec3 L = uSunDirection.xyz;
    float cosRadius = uSunDirection.w, sinRadius = uSunIrradiance.w;
    vec3 R = reflect(-V, N);
    float spread = sunSpecularSpread(m.alphaRoughness, uSunShadowDepth.z, sinRadius, dot(R, L));
    vec3 Ls = normalize(mix(L, sunRepresentativeDirection(L, R, cosRadius, sinRadius), spread));
    float k = smithKIbl(m.perceptualRoughness);
    // Specular at the representative point.
    vec3 Hs = normalize(Ls + V);
    float NdotLs = max(dot(N, Ls), 0.0);
    float VdotHs = clamp(dot(V, Hs), 0.0, 1.0);
    vec3 Fs = fresnelSchlick90(VdotHs, m.f0, m.f90);
#ifdef MATERIAL_IRIDESCENCE
    Fs = mix(Fs, m.iridescenceFresnel, m.iridescenceFactor); // the film (pbr/iridescence.glsl)
#endif
    float D = distributionGgx(clamp(dot(N, Hs), 0.0, 1.0), m.alphaRoughness) *
              sunSpecularNormalisation(m.alphaRoughness, sinRadius, spread, VdotHs);
    vec3 specular = D * geometrySmith(NdotV, NdotLs, k) * Fs / (4.0 * NdotV) * specularCompensation;
    // Diffuse at the centre.
    float NdotL = dot(N, L);
    vec3 H = normalize(L + V);
    vec3 F = fresnelSchlick90(clamp(dot(V, H), 0.0, 1.0), m.f0, m.f90);
#ifdef MATERIAL_IRIDESCENCE
    F = mix(F, m.iridescenceFresnel, m.iridescenceFactor); // the film (pbr/iridescence.glsl)
#endif
    vec3 diffuse = (vec3(1.0) - F) * m.diffuseColor * (INV_PI * max(NdotL, 0.0));
    return NdotL > 0.0 ? (specular + diffuse) * uSunIrradiance.rgb : vec3(0.0);
}
