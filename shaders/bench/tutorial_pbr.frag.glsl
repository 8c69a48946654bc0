// The classic tutorial IBL pipeline's sphere shader, rebuilt for `lookbench bench` as the baseline of
// issue 7's frame goal (renderer/bench/bench_tutorial.h): Cook-Torrance per light with GGX D, Smith
// G with k = (r + 1)^2 / 8 and Fresnel-Schlick through pow(), then irradiance, a prefiltered lookup at
// LOD roughness * 4, the BRDF LUT, ambient (kD diffuse + specular), Reinhard and gamma 2.2, all in
// the one pass that writes the window. Not used to light anything: it is what our frame is measured
// against, written from the published formulas, kept as the tutorial has it (no multiple
// scattering, no energy compensation, no separate display pass).
#include "scene/frame_uniforms.glsl"
#include "pbr/material_uniforms.glsl"
#include "common/constants.glsl"

layout(binding = 5) uniform samplerCube uIrradianceMap;
layout(binding = 6) uniform samplerCube uPrefilteredMap;
layout(binding = 7) uniform sampler2D uBrdfLut;

in vec3 vWorldPosition;
in vec3 vNormal;
in vec2 vUv;

layout(location = 0) out vec4 outColor;

// The tutorial's own forms (vectors and roughness in, k inside), not the renderer/math/brdf.h twins
// of common/brdf.glsl that share the names: this program does not include that file.
float distributionGgx(vec3 N, vec3 H, float roughness)
{
    float a = roughness * roughness;
    float a2 = a * a;
    float NdotH = max(dot(N, H), 0.0);
    float denom = NdotH * NdotH * (a2 - 1.0) + 1.0;
    return a2 / (PI * denom * denom);
}

float geometrySchlickGgx(float NdotV, float roughness)
{
    float r = roughness + 1.0;
    float k = r * r / 8.0;
    return NdotV / (NdotV * (1.0 - k) + k);
}

float geometrySmith(vec3 N, vec3 V, vec3 L, float roughness)
{
    return geometrySchlickGgx(max(dot(N, V), 0.0), roughness) * geometrySchlickGgx(max(dot(N, L), 0.0), roughness);
}

vec3 fresnelSchlick(float cosTheta, vec3 F0)
{
    return F0 + (1.0 - F0) * pow(clamp(1.0 - cosTheta, 0.0, 1.0), 5.0);
}

vec3 fresnelSchlickRoughness(float cosTheta, vec3 F0, float roughness)
{
    return F0 + (max(vec3(1.0 - roughness), F0) - F0) * pow(clamp(1.0 - cosTheta, 0.0, 1.0), 5.0);
}

void main()
{
    vec3 albedo = uBaseColorFactor.rgb;
    float metallic = uSurface.x;
    float roughness = uSurface.y;
    const float ao = 1.0;

    vec3 N = normalize(vNormal);
    vec3 V = normalize(uCameraPosition.xyz - vWorldPosition);
    vec3 R = reflect(-V, N);
    vec3 F0 = mix(vec3(0.04), albedo, metallic);

    vec3 lightPositions[4] = vec3[4](uLightPosition.xyz, uExtraLightPosition[0].xyz, uExtraLightPosition[1].xyz,
                                     uExtraLightPosition[2].xyz);
    vec3 lightColours[4] = vec3[4](uLightRadiance.rgb, uExtraLightRadiance[0].rgb, uExtraLightRadiance[1].rgb,
                                   uExtraLightRadiance[2].rgb);
    vec3 Lo = vec3(0.0);
    for (int i = 0; i < 4; ++i) {
        vec3 L = normalize(lightPositions[i] - vWorldPosition);
        vec3 H = normalize(V + L);
        float distance = length(lightPositions[i] - vWorldPosition);
        vec3 radiance = lightColours[i] * (1.0 / (distance * distance));
        float NDF = distributionGgx(N, H, roughness);
        float G = geometrySmith(N, V, L, roughness);
        vec3 F = fresnelSchlick(max(dot(H, V), 0.0), F0);
        vec3 specular = NDF * G * F / (4.0 * max(dot(N, V), 0.0) * max(dot(N, L), 0.0) + 0.0001);
        vec3 kD = (vec3(1.0) - F) * (1.0 - metallic);
        float NdotL = max(dot(N, L), 0.0);
        Lo += (kD * albedo / PI + specular) * radiance * NdotL;
    }

    vec3 F = fresnelSchlickRoughness(max(dot(N, V), 0.0), F0, roughness);
    vec3 kD = (1.0 - F) * (1.0 - metallic);
    vec3 diffuse = texture(uIrradianceMap, N).rgb * albedo;
    const float MAX_REFLECTION_LOD = 4.0;
    vec3 prefiltered = textureLod(uPrefilteredMap, R, roughness * MAX_REFLECTION_LOD).rgb;
    vec2 brdf = texture(uBrdfLut, vec2(max(dot(N, V), 0.0), roughness)).rg;
    vec3 specular = prefiltered * (F * brdf.x + brdf.y);
    vec3 color = (kD * diffuse + specular) * ao + Lo;
    color = color / (color + vec3(1.0));
    outColor = vec4(pow(color, vec3(1.0 / 2.2)), 1.0);
}
