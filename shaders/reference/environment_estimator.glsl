// The reference mode's environment term (issue 7): a per-pixel Monte Carlo estimate of
// integral L(l) f(v, l) NdotL dl over the environment cube's BASE level (no prefiltered mips, no
// irradiance map, no SH, no split-sum), replacing the split-sum block of pbr.frag.glsl when
// REFERENCE_IBL is defined. The BRDF is the full Cook-Torrance of the punctual path
// (punctual.glsl) with the image-based G remapping k = alpha / 2 (CONVENTIONS.md):
//   f = D G F / (4 NdotV NdotL) * compensation + (1 - F(VdotH)) diffuseColor / pi,
// F = Fresnel-Schlick(VdotH, f0), G = Smith-Schlick-GGX, compensation = the punctual path's
// multiple-scattering energy compensation (1 + f0 (1 / Ess - 1), 1 without USE_MULTISCATTER).
// Specular: GGX visible normals (Heitz 2018), weight F G / G1(V). Diffuse: cosine sampling,
// weight (1 - F) diffuseColor. Both lobes take their own direction from the same rotated point.
// renderer/render/reference_sampling.h is the C++ twin (the tests' reference).
#include "common/brdf.glsl"
#include "common/sampling.glsl"
#include "pbr/material_info.glsl"
#include "reference/random.glsl"
#include "reference/reference_uniforms.glsl"
#include "scene/frame_uniforms.glsl"

layout(binding = 8) uniform samplerCube uEnvironmentMap;

vec3 referenceEnvironmentRadiance(vec3 worldDirection)
{
    return textureLod(uEnvironmentMap, environmentDirection(worldDirection), 0.0).rgb * uEnvironment.x;
}

// A GGX visible normal around +Z for the tangent-space view ve (Heitz 2018, "Sampling the GGX
// Distribution of Visible Normals"); pdf over half vectors = G1(v) max(0, v.h) D(h) / v.z.
vec3 sampleGgxVisibleNormal(vec3 ve, float alpha, vec2 xi)
{
    vec3 vh = normalize(vec3(alpha * ve.x, alpha * ve.y, ve.z));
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
    return normalize(vec3(alpha * nh.x, alpha * nh.y, max(0.0, nh.z)));
}

// Exact Smith G1 of GGX: the masking the visible-normal pdf carries (not the Schlick fit).
float smithG1Ggx(float NdotV, float alpha)
{
    float a2 = alpha * alpha;
    return 2.0 * NdotV / (NdotV + sqrt(a2 + (1.0 - a2) * NdotV * NdotV));
}

vec3 cosineSampleHemisphere(vec2 xi)
{
    float r = sqrt(xi.x);
    float phi = TWO_PI * xi.y;
    return vec3(r * cos(phi), r * sin(phi), sqrt(max(1.0 - xi.x, 0.0)));
}

// The whole environment contribution (diffuse * ao + specular * specular AO, as the split-sum
// path adds it). specularCompensation: directEnergyCompensation() of multiscatter.glsl.
vec3 referenceEnvironmentLighting(MaterialInfo m, vec3 N, vec3 V, float NdotV, vec3 specularCompensation)
{
    vec3 t, b;
    orthonormalBasis(N, t, b);
    vec3 ve = vec3(dot(V, t), dot(V, b), NdotV);
    uint count = max(uReference.y, 1u);
    vec2 rotation = cranleyPattersonRotation(uvec2(gl_FragCoord.xy), uReference.x);
    float k = smithKIbl(m.perceptualRoughness);
    float alpha = m.alphaRoughness;
    vec3 specular = vec3(0.0), diffuse = vec3(0.0);
#ifdef MATERIAL_TRANSMISSION
    vec3 T = refract(-V, N, 1.0 / m.ior);
    bool refracts = dot(T, T) > 0.0;
    vec3 tt, tb;
    orthonormalBasis(refracts ? T : N, tt, tb);
    vec3 transmitted = vec3(0.0);
    float transmittedWeight = 0.0;
#endif
    for (uint i = 0u; i < count; ++i) {
        vec2 xi = fract(hammersley(i, count) + rotation);

        vec3 hTs = sampleGgxVisibleNormal(ve, alpha, xi);
        vec3 H = hTs.x * t + hTs.y * b + hTs.z * N;
        vec3 L = reflect(-V, H);
        float NdotL = dot(N, L);
        if (NdotL > 0.0) {
            float VdotH = clamp(dot(V, H), 0.0, 1.0);
            float weight = G_Smith(NdotV, NdotL, k) / smithG1Ggx(NdotV, alpha);
            specular += referenceEnvironmentRadiance(L) * F_Schlick(VdotH, m.f0) * weight;
        }

        vec3 lTs = cosineSampleHemisphere(xi);
        vec3 Ld = lTs.x * t + lTs.y * b + lTs.z * N;
        vec3 Hd = normalize(Ld + V);
        diffuse += referenceEnvironmentRadiance(Ld) * (vec3(1.0) - F_Schlick(clamp(dot(V, Hd), 0.0, 1.0), m.f0));

#ifdef MATERIAL_TRANSMISSION
        // The real-time path's refracted lobe is the prefilter around T (Karis: N = V = T, NdotL
        // weighted); estimated here from the base level with the same GGX lobe.
        if (refracts) {
            vec3 hT = importanceSampleGGX(xi, alpha);
            vec3 Ht = hT.x * tt + hT.y * tb + hT.z * T;
            vec3 Lt = reflect(-T, Ht);
            float w = dot(T, Lt);
            if (w > 0.0) {
                transmitted += referenceEnvironmentRadiance(Lt) * w;
                transmittedWeight += w;
            }
        }
#endif
    }
    specular *= specularCompensation / float(count);
    diffuse *= m.diffuseColor / float(count);
#ifdef MATERIAL_TRANSMISSION
    if (refracts && transmittedWeight > 0.0) {
        vec3 throughput = vec3(1.0) - F_Schlick(NdotV, m.f0);
        diffuse = mix(diffuse, transmitted / transmittedWeight * m.baseColor * throughput, m.transmission);
    }
#endif
    float specularAo = mix(1.0, specularOcclusionFromAo(NdotV, m.ao, m.alphaRoughness), m.specularOcclusion);
    return diffuse * m.ao + specular * specularAo;
}
