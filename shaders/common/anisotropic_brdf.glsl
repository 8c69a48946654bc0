// The anisotropic GGX lobe (KHR_materials_anisotropy, docs/lobe-anisotropy.md). C++ twin:
// renderer/math/anisotropic_brdf.h, same function names. Plain functions: the real-time lobe
// (pbr/anisotropy.glsl) and the reference estimator both use them.
#include "common/constants.glsl"

// glTF's pair: alpha_t = mix(alpha, 1, strength^2) along the anisotropy direction, alpha_b = alpha.
vec2 anisotropicAlphas(float alpha, float strength)
{
    return vec2(mix(alpha, 1.0, strength * strength), alpha);
}

// 1 / (pi at ab ((TdotH / at)^2 + (BdotH / ab)^2 + NdotH^2)^2), in the Sample Viewer's form.
float distributionGgxAnisotropic(float NdotH, float TdotH, float BdotH, float at, float ab)
{
    float a2 = at * ab;
    vec3 f = vec3(ab * TdotH, at * BdotH, a2 * NdotH);
    float w2 = a2 / max(dot(f, f), 1e-30);
    return a2 * w2 * w2 / PI;
}

// Height-correlated Smith G2 / (4 NdotL NdotV) of the anisotropic GGX (Heitz 2014).
float visibilityGgxAnisotropic(float NdotL, float NdotV, float TdotV, float BdotV, float TdotL, float BdotL, float at,
                               float ab)
{
    float ggxV = NdotL * length(vec3(at * TdotV, ab * BdotV, NdotV));
    float ggxL = NdotV * length(vec3(at * TdotL, ab * BdotL, NdotL));
    return 0.5 / max(ggxV + ggxL, 1e-30);
}

float smithG1GgxAnisotropic(float NdotV, float TdotV, float BdotV, float at, float ab)
{
    return 2.0 * NdotV / (NdotV + length(vec3(at * TdotV, ab * BdotV, NdotV)));
}

// The BRDF LUT's stand-in roughness for the anisotropic lobe: sqrt((alpha_t + alpha_b) / 2).
float anisotropicLutRoughness(float alpha, float strength)
{
    vec2 a = anisotropicAlphas(alpha, strength);
    return sqrt(0.5 * (a.x + a.y));
}

// Filament's and the Sample Viewer's bent normal for the image-based light: toward the normal of
// the plane through B and V, by (1 - strength (1 - r))^4 less as the lobe is less stretched.
vec3 anisotropicBentNormal(vec3 N, vec3 B, vec3 V, float strength, float perceptualRoughness)
{
    vec3 anisotropicNormal = cross(cross(B, V), B);
    float bend = 1.0 - strength * (1.0 - perceptualRoughness);
    float w = bend * bend * bend * bend;
    vec3 bent = anisotropicNormal * (1.0 - w) + N * w;
    float len = length(bent);
    return len > 1e-9 ? bent / len : N;
}

// A visible normal of the stretched GGX for the frame-space view ve (Heitz 2018).
vec3 sampleGgxVisibleNormalAnisotropic(vec3 ve, float at, float ab, vec2 xi)
{
    vec3 vh = normalize(vec3(at * ve.x, ab * ve.y, ve.z));
    float lensq = vh.x * vh.x + vh.y * vh.y;
    vec3 t1 = lensq > 0.0 ? vec3(-vh.y, vh.x, 0.0) * inversesqrt(lensq) : vec3(1.0, 0.0, 0.0);
    vec3 t2 = cross(vh, t1);
    float r = sqrt(xi.x);
    float phi = TWO_PI * xi.y;
    float p1 = r * cos(phi);
    float p2 = r * sin(phi);
    float s = 0.5 * (1.0 + vh.z);
    p2 = (1.0 - s) * sqrt(max(1.0 - p1 * p1, 0.0)) + s * p2;
    vec3 nh = p1 * t1 + p2 * t2 + sqrt(max(0.0, 1.0 - p1 * p1 - p2 * p2)) * vh;
    return normalize(vec3(at * nh.x, ab * nh.y, max(0.0, nh.z)));
}
