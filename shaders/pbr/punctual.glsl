// The point light: radiance = colour * intensity / d^2, Cook-Torrance with GGX D, Smith-Schlick-GGX G
// with the direct-lighting k = (r + 1)^2 / 8 (Karis 2013) and Fresnel-Schlick.
//
// Written for a software GPU, where every light costs every pixel its full arithmetic (llvmpipe runs
// both sides of each branch): what depends only on the surface and the view is computed once per
// pixel (PunctualSurface), G / (4 NdotV NdotL) is folded into one visibility term, the Schlick power
// is multiplied out, and the NdotL <= 0 case is a select, not an early return. The same formulas as
// renderer/math/brdf.h, rearranged; results agree to float rounding.
#include "common/brdf.glsl"
#include "scene/frame_uniforms.glsl"

vec3 pointLightRadiance(vec3 worldPosition, out vec3 L)
{
    vec3 toLight = uLightPosition.xyz - worldPosition;
    float d2 = max(dot(toLight, toLight), 1e-8);
    L = toLight * inversesqrt(d2);
    return uLightRadiance.rgb / d2;
}

vec3 extraPointLightRadiance(int i, vec3 worldPosition, out vec3 L)
{
    vec3 toLight = uExtraLightPosition[i].xyz - worldPosition;
    float d2 = max(dot(toLight, toLight), 1e-8);
    L = toLight * inversesqrt(d2);
    return uExtraLightRadiance[i].rgb / d2;
}

// The light-independent part of the punctual BRDF at one pixel.
struct PunctualSurface {
    vec3 N;
    vec3 V;
    float k;             // Smith-Schlick remapping for direct light
    float specularScale; // alpha^2 / (4 pi (NdotV (1 - k) + k)): D's numerator and G's view half over 4 NdotV
    vec3 specularCompensation;
    vec3 diffuse;        // diffuseColor / pi
};

PunctualSurface punctualSurface(MaterialInfo m, vec3 N, vec3 V, vec3 specularCompensation)
{
    PunctualSurface s;
    s.N = N;
    s.V = V;
    s.k = smithKDirect(m.perceptualRoughness);
    float NdotV = max(dot(N, V), 1e-4);
    float a2 = m.alphaRoughness * m.alphaRoughness;
    s.specularScale = a2 / (4.0 * PI * (NdotV * (1.0 - s.k) + s.k));
    s.specularCompensation = specularCompensation;
    s.diffuse = m.diffuseColor * INV_PI;
    return s;
}

// Reflected radiance for unit incoming radiance, times NdotL: (kd diffuse / pi + D G F / (4 NdotV NdotL)) NdotL.
// With G = G1(V) G1(L), G1(X) = NdotX / (NdotX (1 - k) + k), the NdotV and NdotL of G cancel the
// denominator's, leaving specular * NdotL = D' F NdotL / (d^2 (NdotL (1 - k) + k)) * specularScale.
vec3 punctualBrdfCosine(MaterialInfo m, PunctualSurface s, vec3 L)
{
    float NdotL = dot(s.N, L);
    vec3 H = normalize(L + s.V);
    float NdotH = clamp(dot(s.N, H), 0.0, 1.0);
    float x = 1.0 - clamp(dot(s.V, H), 0.0, 1.0);
    float x2 = x * x;
    vec3 F = m.f0 + (vec3(1.0) - m.f0) * (x2 * x2 * x); // Schlick 1994
    float a = m.alphaRoughness;
    float d = NdotH * NdotH * (a - 1.0) * (a + 1.0) + 1.0; // GGX denominator, as D_GGX
    float cosL = max(NdotL, 0.0);
    float specular = s.specularScale * cosL / (d * d * (cosL * (1.0 - s.k) + s.k));
    vec3 result = F * (specular * s.specularCompensation) + (1.0 - F) * s.diffuse * cosL;
    // Below the horizon no light arrives (and H may be degenerate there): a select, not a branch.
    return NdotL > 0.0 ? result : vec3(0.0);
}
