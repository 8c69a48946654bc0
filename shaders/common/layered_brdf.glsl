// The layered lobes' BRDF pieces. C++ twin: renderer/math/layered_brdf.h, same function names
// (docs/lobe-clearcoat.md, docs/lobe-sheen.md).
#include "common/brdf.glsl"

// IOR 1.5 in air, fixed by KHR_materials_clearcoat.
const float CLEARCOAT_F0 = 0.04;

// Estevez & Kulla 2017's Charlie sheen distribution, alpha = sheen roughness^2 (>= 0.07^2).
float distributionCharlie(float NdotH, float alpha)
{
    float invAlpha = 1.0 / alpha;
    float sin2 = max(1.0 - NdotH * NdotH, 0.0);
    return (2.0 + invAlpha) * pow(sin2, 0.5 * invAlpha) / TWO_PI;
}

// Neubelt & Pettineo 2013: 1 / (4 (NdotL + NdotV - NdotL NdotV)).
float visibilityNeubelt(float NdotL, float NdotV)
{
    return 1.0 / (4.0 * (NdotL + NdotV - NdotL * NdotV));
}

// Fresnel-Schlick with a free F90 (KHR_materials_specular).
vec3 fresnelSchlick90(float cosTheta, vec3 F0, vec3 F90)
{
    float f = pow(clamp(1.0 - cosTheta, 0.0, 1.0), 5.0);
    return F0 + (F90 - F0) * f;
}

// The white GGX coat lobe times NdotL, Smith-Schlick remapping k (Fresnel at VdotH, F0 = 0.04).
float clearcoatBrdfCosine(float perceptualRoughness, float k, vec3 Nc, vec3 V, vec3 L)
{
    float NdotL = dot(Nc, L);
    float NdotV = clamp(dot(Nc, V), 1e-4, 1.0);
    vec3 H = normalize(L + V);
    float NdotH = clamp(dot(Nc, H), 0.0, 1.0);
    float VdotH = clamp(dot(V, H), 0.0, 1.0);
    float D = distributionGgx(NdotH, perceptualRoughness * perceptualRoughness);
    float F = fresnelSchlick(VdotH, vec3(CLEARCOAT_F0)).x;
    float value = D * geometrySchlickGgx(NdotV, k) * geometrySchlickGgx(max(NdotL, 0.0), k) * F / (4.0 * NdotV);
    return NdotL > 0.0 ? value : 0.0;
}

// The white sheen lobe times NdotL at perceptual roughness r (already clamped).
float sheenBrdfCosine(float r, vec3 N, vec3 V, vec3 L)
{
    float NdotL = dot(N, L);
    float NdotV = clamp(dot(N, V), 1e-4, 1.0);
    float NdotH = clamp(dot(N, normalize(L + V)), 0.0, 1.0);
    float cosL = max(NdotL, 0.0);
    float value = distributionCharlie(NdotH, r * r) * visibilityNeubelt(cosL, NdotV) * cosL;
    return NdotL > 0.0 ? value : 0.0;
}
