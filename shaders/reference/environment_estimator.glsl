// The reference mode's environment term (issue 7): a per-pixel Monte Carlo estimate of
// integral L(l) f(v, l) NdotL dl over the environment cube's BASE level (no prefiltered mips, no
// irradiance map, no SH, no split-sum), replacing the split-sum block of pbr.frag.glsl when
// REFERENCE_IBL is defined. The BRDF is the full Cook-Torrance of the punctual path
// (punctual.glsl) with the image-based G remapping k = alpha / 2 (CONVENTIONS.md):
//   f = D G F / (4 NdotV NdotL) * compensation + (1 - F(VdotH)) diffuseColor / pi,
// F = Fresnel-Schlick(VdotH, f0), G = Smith-Schlick-GGX, compensation = the punctual path's
// multiple-scattering energy compensation (1 + f0 (1 / Ess - 1), 1 without USE_MULTISCATTER).
// Under MATERIAL_ANISOTROPY the specular lobe is the true anisotropic GGX with the height-correlated
// Smith, sampled by its own visible normals, and Ess is the lobe's albedo estimated by those samples
// (docs/lobe-anisotropy.md; C++ twin: renderer/math/anisotropic_brdf.h).
// Three techniques per sample, combined by multiple importance sampling (Veach 1997, power
// heuristic with beta = 2, one sample each: a direction drawn by technique i contributes
// f L p_i / (p_ggx^2 + p_cos^2 + p_env^2)): GGX visible normals (Heitz 2018), cosine, and the
// environment's luminance
// (renderer/math/reference_environment_sampling.h), so small bright lights converge as fast as broad sky.
// renderer/math/reference_sampling.h is the C++ twin of the BRDF and the BRDF samplers.
// Every direction is traced against the scene (reference/scene_rays.glsl, issue 22): one the sphere,
// the plane or the model blocks contributes nothing (occlusion only, no interreflection).
#include "common/brdf.glsl"
#include "common/layered_brdf.glsl"
#include "common/anisotropic_brdf.glsl"
#include "common/iridescence.glsl"
#include "common/cube_map.glsl"
#include "common/sampling.glsl"
#include "pbr/material_info.glsl"
#include "reference/random.glsl"
#include "reference/reference_uniforms.glsl"
#include "reference/scene_rays.glsl"
#include "scene/frame_uniforms.glsl"
#ifdef MATERIAL_VOLUME
#include "pbr/volume.glsl"
#endif

layout(binding = 8) uniform samplerCube uEnvironmentMap;
// Environment importance sampling: inclusive CDF over the texels of an N^2-per-face level, and per
// texel P / texel area in face coordinates (nearest lookup: the texel a direction falls in).
layout(std430, binding = 1) readonly buffer ReferenceEnvironmentCdf {
    float uEnvironmentCdf[];
};
layout(binding = 14) uniform samplerCube uEnvironmentAreaDensity;

vec3 referenceEnvironmentRadiance(vec3 worldDirection)
{
    return textureLod(uEnvironmentMap, environmentDirection(worldDirection), 0.0).rgb * uEnvironment.x;
}

// C++ twin: reference::cosineSampleHemisphere() in renderer/math/reference_sampling.h.
vec3 cosineSampleHemisphere(vec2 xi)
{
    float r = sqrt(xi.x);
    float phi = TWO_PI * xi.y;
    return vec3(r * cos(phi), r * sin(phi), sqrt(max(1.0 - xi.x, 0.0)));
}

// A world direction drawn from the environment distribution (uReference.z = N, the face size).
vec3 sampleEnvironmentDirection(vec2 xi)
{
    int n = int(uReference.z);
    int count = 6 * n * n;
    int lo = 0, hi = count - 1;
    while (lo < hi) { // first texel whose inclusive CDF exceeds xi.x
        int mid = (lo + hi) / 2;
        if (uEnvironmentCdf[mid] > xi.x)
            hi = mid;
        else
            lo = mid + 1;
    }
    float c0 = lo > 0 ? uEnvironmentCdf[lo - 1] : 0.0;
    float u = clamp((xi.x - c0) / max(uEnvironmentCdf[lo] - c0, 1e-30), 0.0, 1.0);
    int face = lo / (n * n);
    int texel = lo - face * n * n;
    vec2 st = (vec2(float(texel % n), float(texel / n)) + vec2(u, xi.y)) / float(n);
    vec3 envDirection = normalize(cubeFaceDirection(face, st));
    return transpose(mat3(uEnvRotation)) * envDirection; // environment frame -> world
}

float environmentPdf(vec3 worldDirection)
{
    vec3 d = environmentDirection(worldDirection);
    vec3 a = abs(d);
    float major = max(a.x, max(a.y, a.z));
    return textureLod(uEnvironmentAreaDensity, d, 0.0).r / (major * major * major);
}

// One direction's share of each lobe, drawn by technique `technique` (0 GGX, 1 cosine, 2 environment).
// The power heuristic rather than the balance one: on a near-mirror, cosine and environment samples
// that land in the GGX tail would otherwise keep a weight comparable to the GGX samples' (measured:
// 1.5 % per-pixel noise at 64 spp on a r = 0.03 metal, against 0.1 % with the power heuristic).
// Each lobe's share alone is an unbiased estimate of that lobe's integral (MIS weights sum to 1 per
// direction whatever the integrand), so AO and specular occlusion apply per lobe as in real time.
void referenceSample(int technique, bool useCosine, MaterialInfo m, vec3 origin, vec3 N, vec3 V, float NdotV, vec3 L,
                     float k, float g1, inout vec3 specularSum, inout vec3 diffuseSum)
{
    float NdotL = dot(N, L);
    if (NdotL <= 0.0 || sceneOccluded(origin, L, 1e30))
        return;
    vec3 H = normalize(L + V);
    float NdotH = clamp(dot(N, H), 0.0, 1.0);
    float VdotH = clamp(dot(V, H), 0.0, 1.0);
#ifdef MATERIAL_ANISOTROPY
    // The true anisotropic lobe (docs/lobe-anisotropy.md): D and the height-correlated V.
    vec3 T = m.anisotropicT, B = m.anisotropicB;
    vec2 a = anisotropicAlphas(m.alphaRoughness, m.anisotropyStrength);
    float D = distributionGgxAnisotropic(NdotH, dot(T, H), dot(B, H), a.x, a.y);
    float specularCosine = D * visibilityGgxAnisotropic(NdotL, NdotV, dot(T, V), dot(B, V), dot(T, L), dot(B, L), a.x, a.y) * NdotL;
#else
    float D = distributionGgx(NdotH, m.alphaRoughness);
    float specularCosine = D * geometrySmith(NdotV, NdotL, k) / (4.0 * NdotV); // f_s NdotL = D G F / (4 NdotV)
#endif
    vec3 F = fresnelSchlick90(VdotH, m.f0, m.f90);
#ifdef MATERIAL_IRIDESCENCE
    // The film's Fresnel at this sample's VdotH (the real-time path takes it once, at NdotV).
    F = mix(F, iridescenceFresnel(m.f0, m.f90, m.iridescenceIor, m.iridescenceThickness, VdotH), m.iridescenceFactor);
#endif
    // Visible-normal density of l: G1(v) D / (4 NdotV) (the VdotH of the half-vector density cancels
    // the reflection Jacobian 1 / (4 VdotH)).
    vec3 pdfs = vec3(g1 * D / (4.0 * NdotV), useCosine ? NdotL * INV_PI : 0.0, environmentPdf(L));
    float own = technique == 0 ? pdfs.x : (technique == 1 ? pdfs.y : pdfs.z);
    vec3 radiance = referenceEnvironmentRadiance(L) * (own / dot(pdfs, pdfs));
    specularSum += specularCosine * F * radiance;
    diffuseSum += (vec3(1.0) - F) * (INV_PI * NdotL) * radiance;
}

// The whole environment contribution (diffuse * ao + specular * specular AO, as the split-sum
// path adds it). specularCompensation: directEnergyCompensation() of multiscatter.glsl.
vec3 referenceEnvironmentLighting(MaterialInfo m, vec3 worldPosition, vec3 N, vec3 V, float NdotV,
                                  vec3 specularCompensation)
{
    vec3 origin = sceneRayOrigin(worldPosition, N);
    vec3 t, b;
    orthonormalBasis(N, t, b);
#ifdef MATERIAL_ANISOTROPY
    // Visible normals of the stretched lobe, in the anisotropy frame.
    t = m.anisotropicT;
    b = m.anisotropicB;
    vec2 anisotropicAlpha = anisotropicAlphas(m.alphaRoughness, m.anisotropyStrength);
    float lobeAlbedo = 0.0; // the white lobe's albedo, estimated by the same samples (G2 / G1 each)
#endif
    vec3 ve = vec3(dot(V, t), dot(V, b), NdotV);
    uint count = max(uReference.y, 1u);
    vec2 rotation = cranleyPattersonRotation(uvec2(gl_FragCoord.xy), uReference.x);
    // The environment technique gets its own rotation: the same point for all three would put the
    // light samples in lockstep with the BRDF ones.
    vec2 lightRotation = cranleyPattersonRotation(uvec2(gl_FragCoord.xy), uReference.x ^ 0x5bd1e995u);
    float k = smithKIbl(m.perceptualRoughness);
    float alpha = m.alphaRoughness;
    float g1 = smithG1Ggx(NdotV, alpha);
#ifdef MATERIAL_ANISOTROPY
    g1 = smithG1GgxAnisotropic(NdotV, ve.x, ve.y, anisotropicAlpha.x, anisotropicAlpha.y);
#endif
    // A technique with no lobe to serve is left out of the sum (its count is 0): cosine samples on a
    // metal only add the GGX tail's noise.
    bool useCosine = max(m.diffuseColor.r, max(m.diffuseColor.g, m.diffuseColor.b)) > 0.0;
    vec3 specular = vec3(0.0), diffuse = vec3(0.0);
#ifdef MATERIAL_TRANSMISSION
#ifdef MATERIAL_VOLUME
    // The same single refraction through a slab of the material's thickness as the real-time path
    // (pbr/volume.glsl): the lobe about its exit direction, absorbed along it (not traced through the mesh).
    VolumeLookup volume = volumeTransmissionLookup(worldPosition, N, V, uCameraPosition.xyz, m.ior, m.thickness,
                                                   uVolume.rgb);
    vec3 T = volume.direction;
    float transmittedAlpha = max(transmissionRoughness(m.perceptualRoughness, m.ior), MIN_SHADING_ROUGHNESS);
    transmittedAlpha *= transmittedAlpha;
#else
    vec3 T = refract(-V, N, 1.0 / m.ior);
    float transmittedAlpha = alpha;
#endif
    bool refracts = dot(T, T) > 0.0;
    vec3 tt, tb;
    orthonormalBasis(refracts ? T : N, tt, tb);
    vec3 transmitted = vec3(0.0);
    float transmittedWeight = 0.0;
#endif
    for (uint i = 0u; i < count; ++i) {
        vec2 point = hammersley(i, count);
        vec2 xi = fract(point + rotation);
#ifdef MATERIAL_ANISOTROPY
        vec3 hTs = sampleGgxVisibleNormalAnisotropic(ve, anisotropicAlpha.x, anisotropicAlpha.y, xi);
        vec3 lTsSpecular = reflect(-ve, hTs);
        if (lTsSpecular.z > 0.0)
            lobeAlbedo += 4.0 * lTsSpecular.z * NdotV / g1 *
                          visibilityGgxAnisotropic(lTsSpecular.z, NdotV, ve.x, ve.y, lTsSpecular.x, lTsSpecular.y,
                                                   anisotropicAlpha.x, anisotropicAlpha.y);
#else
        vec3 hTs = sampleGgxVisibleNormal(ve, alpha, xi);
#endif
        referenceSample(0, useCosine, m, origin, N, V, NdotV, reflect(-V, hTs.x * t + hTs.y * b + hTs.z * N), k, g1, specular, diffuse);
        vec3 lTs = cosineSampleHemisphere(xi);
        if (useCosine)
            referenceSample(1, true, m, origin, N, V, NdotV, lTs.x * t + lTs.y * b + lTs.z * N, k, g1, specular, diffuse);
        referenceSample(2, useCosine, m, origin, N, V, NdotV, sampleEnvironmentDirection(fract(point + lightRotation)), k, g1, specular,
                        diffuse);
#ifdef MATERIAL_TRANSMISSION
        // The real-time path's refracted lobe is the prefilter around T (Karis: N = V = T, NdotL
        // weighted); estimated here from the base level with the same GGX lobe (a ratio estimate:
        // consistent, its bias falls with the samples).
        if (refracts) {
            vec3 hT = importanceSampleGgx(xi, transmittedAlpha);
            vec3 Lt = reflect(-T, hT.x * tt + hT.y * tb + hT.z * T);
            float w = dot(T, Lt);
            if (w > 0.0) {
                transmitted += referenceEnvironmentRadiance(Lt) * w;
                transmittedWeight += w;
            }
        }
#endif
    }
#if defined(MATERIAL_ANISOTROPY) && defined(USE_MULTISCATTER)
    // The compensation 1 + f0 (1 / E - 1) with the true lobe's albedo E (the real-time path can only
    // read the isotropic LUT at a stand-in roughness: that difference is part of what is measured).
    specularCompensation = 1.0 + m.f0 * (1.0 / max(lobeAlbedo / float(count), 1e-4) - 1.0);
#endif
    specular *= specularCompensation / float(count);
    diffuse *= m.diffuseColor / float(count);
#ifdef MATERIAL_TRANSMISSION
    if (refracts && transmittedWeight > 0.0) {
        vec3 throughput = vec3(1.0) - fresnelSchlick90(NdotV, m.f0, m.f90);
#ifdef MATERIAL_VOLUME
        throughput *= volume.transmittance;
#endif
        diffuse = mix(diffuse, transmitted / transmittedWeight * m.baseColor * throughput, m.transmission);
    }
#endif
    float specularAo = mix(1.0, specularOcclusionFromAo(NdotV, m.ao, m.alphaRoughness), m.specularOcclusion);
    return diffuse * m.ao + specular * specularAo;
}
