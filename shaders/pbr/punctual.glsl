// The point light: radiance = colour * intensity / d^2, Cook-Torrance with GGX D, Smith-Schlick-GGX G
// with the direct-lighting k = (r + 1)^2 / 8 (Karis 2013) and Fresnel-Schlick.
//
// Written for a software GPU, where every light costs every pixel its full arithmetic (llvmpipe runs
// both sides of each branch): what depends only on the surface and the view is computed once per
// pixel (PunctualSurface), G / (4 NdotV NdotL) is folded into one visibility term, the Schlick power
// is multiplied out, 1 / d^2 is the square of the inverse square root that normalises L (a division
// costs a software GPU many multiplies), and the NdotL <= 0 case is a select, not an early return.
// The same formulas as renderer/math/brdf.h, rearranged; results agree to float rounding.
#include "common/brdf.glsl"
#include "scene/frame_uniforms.glsl"

vec3 pointLightRadiance(vec3 worldPosition, out vec3 L)
{
    vec3 toLight = uLightPosition.xyz - worldPosition;
    float invDistance = inversesqrt(max(dot(toLight, toLight), 1e-8));
    L = toLight * invDistance;
    return uLightRadiance.rgb * (invDistance * invDistance);
}

vec3 extraPointLightRadiance(int i, vec3 worldPosition, out vec3 L)
{
    vec3 toLight = uExtraLightPosition[i].xyz - worldPosition;
    float invDistance = inversesqrt(max(dot(toLight, toLight), 1e-8));
    L = toLight * invDistance;
    return uExtraLightRadiance[i].rgb * (invDistance * invDistance);
}

// The light-independent part of the punctual BRDF at one pixel.
struct PunctualSurface {
    vec3 N;
    vec3 V;
    float NdotV;         // unclamped: the half vector's cosine takes the true value
    float k;             // Smith-Schlick remapping for direct light
    float oneMinusK;
    float alphaSquaredMinusOne; // GGX denominator's (a^2 - 1), as (a - 1)(a + 1)
    float specularScale; // alpha^2 / (4 pi (NdotV (1 - k) + k)): D's numerator and G's view half over 4 NdotV
    vec3 specularCompensation;
    vec3 f90MinusF0;     // Schlick's (F90 - F0); F90 = 1 but under KHR_materials_specular
    vec3 diffuse;        // diffuseColor / pi
};

PunctualSurface punctualSurface(MaterialInfo m, vec3 N, vec3 V, vec3 specularCompensation)
{
    PunctualSurface s;
    s.N = N;
    s.V = V;
    s.NdotV = dot(N, V);
    s.k = smithKDirect(m.perceptualRoughness);
    s.oneMinusK = 1.0 - s.k;
    float a = m.alphaRoughness;
    s.alphaSquaredMinusOne = (a - 1.0) * (a + 1.0);
    s.specularScale = a * a / (4.0 * PI * (max(s.NdotV, 1e-4) * s.oneMinusK + s.k));
    s.specularCompensation = specularCompensation;
    s.f90MinusF0 = m.f90 - m.f0;
    s.diffuse = m.diffuseColor * INV_PI;
    return s;
}

// Reflected radiance for unit incoming radiance, times NdotL: (kd diffuse / pi + D G F / (4 NdotV NdotL)) NdotL.
// With G = G1(V) G1(L), G1(X) = NdotX / (NdotX (1 - k) + k), the NdotV and NdotL of G cancel the
// denominator's, leaving specular * NdotL = D' F NdotL / (d^2 (NdotL (1 - k) + k)) * specularScale.
// The half vector is never formed: with |L + V|^2 = 2 + 2 LdotV, NdotH = (NdotL + NdotV) / |L + V|
// and VdotH = (1 + LdotV) / |L + V| (Karis 2013's trick, as Unreal's BxDF context): two dot products
// and one inverse square root where normalize(L + V) and two more dots cost a software GPU twice that.
// F kd diffuse + F spec = diffuse + F (spec - diffuse) with kd = 1 - F.
vec3 punctualBrdfCosine(MaterialInfo m, PunctualSurface s, vec3 L)
{
    float NdotL = dot(s.N, L);
    float LdotV = dot(L, s.V);
    // L = -V (light straight behind the surface seen head-on) has no half vector; NdotL < 0 there.
    float invLengthLV = inversesqrt(max(2.0 + 2.0 * LdotV, 1e-8));
    float NdotH = clamp((NdotL + s.NdotV) * invLengthLV, 0.0, 1.0);
    float x = 1.0 - clamp((1.0 + LdotV) * invLengthLV, 0.0, 1.0);
    float x2 = x * x;
    vec3 F = m.f0 + s.f90MinusF0 * (x2 * x2 * x); // Schlick 1994
#ifdef MATERIAL_IRIDESCENCE
    F = mix(F, m.iridescenceFresnel, m.iridescenceFactor); // the film (pbr/iridescence.glsl)
#endif
    float d = NdotH * NdotH * s.alphaSquaredMinusOne + 1.0; // GGX denominator, as distributionGgx
    float cosL = max(NdotL, 0.0);
    float specular = s.specularScale * cosL / (d * d * (cosL * s.oneMinusK + s.k));
    vec3 diffuse = s.diffuse * cosL;
    vec3 result = F * (specular * s.specularCompensation - diffuse) + diffuse;
    // Below the horizon no light arrives: a select, not a branch.
    return NdotL > 0.0 ? result : vec3(0.0);
}
