// Microfacet BRDF pieces. C++ twin: renderer/math/brdf.h (the tests' reference), same function names.
#include "constants.glsl"

// GGX / Trowbridge-Reitz NDF, alpha = roughness^2 (Walter et al. 2007). (a2 - 1) as (a - 1)(a + 1).
float distributionGgx(float NdotH, float alpha)
{
    float a2 = alpha * alpha;
    float d = NdotH * NdotH * (alpha - 1.0) * (alpha + 1.0) + 1.0;
    return a2 / (PI * d * d);
}

// Schlick-GGX for one direction with remapping k (Karis 2013).
float geometrySchlickGgx(float NdotX, float k)
{
    return NdotX / (NdotX * (1.0 - k) + k);
}

float geometrySmith(float NdotV, float NdotL, float k)
{
    return geometrySchlickGgx(NdotV, k) * geometrySchlickGgx(NdotL, k);
}

// Exact Smith G1 of GGX: the masking the visible-normal pdf carries (not the Schlick fit).
// C++ twin: smithG1Ggx() in renderer/math/brdf_lut_reference.h.
float smithG1Ggx(float NdotV, float alpha)
{
    float a2 = alpha * alpha;
    return 2.0 * NdotV / (NdotV + sqrt(a2 + (1.0 - a2) * NdotV * NdotV));
}

float smithKIbl(float roughness) { return roughness * roughness * 0.5; }
float smithKDirect(float roughness) { return (roughness + 1.0) * (roughness + 1.0) / 8.0; }

// Fresnel-Schlick (Schlick 1994).
vec3 fresnelSchlick(float cosTheta, vec3 F0)
{
    float f = pow(clamp(1.0 - cosTheta, 0.0, 1.0), 5.0);
    return F0 + (vec3(1.0) - F0) * f;
}
