// The point light: radiance = colour * intensity / d^2, Cook-Torrance with GGX D, Smith-Schlick-GGX G
// with the direct-lighting k = (r + 1)^2 / 8 (Karis 2013) and Fresnel-Schlick.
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

// Reflected radiance for unit incoming radiance, times NdotL: (kd diffuse / pi + D G F / (4 NdotV NdotL)) NdotL.
vec3 punctualBrdfCosine(MaterialInfo m, vec3 N, vec3 V, vec3 L, vec3 specularCompensation)
{
    float NdotL = dot(N, L);
    if (NdotL <= 0.0)
        return vec3(0.0);
    vec3 H = normalize(L + V);
    float NdotV = max(dot(N, V), 1e-4);
    float NdotH = clamp(dot(N, H), 0.0, 1.0);
    float VdotH = clamp(dot(V, H), 0.0, 1.0);
    float D = D_GGX(NdotH, m.alphaRoughness);
    float G = G_Smith(NdotV, NdotL, smithKDirect(m.perceptualRoughness));
    vec3 F = F_Schlick(VdotH, m.f0);
    vec3 specular = D * G * F / (4.0 * NdotV * NdotL) * specularCompensation;
    vec3 diffuse = (1.0 - F) * m.diffuseColor * INV_PI;
    return (diffuse + specular) * NdotL;
}
