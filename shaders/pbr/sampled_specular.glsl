// The environment's specular lobe by filtered importance sampling (SAMPLED_SPECULAR_IBL; Colbert &
// Krivanek 2007, GPU Gems 3 ch. 20) in place of the split sum's one prefiltered lookup: the true
// lobe's visible normals at this pixel's V (one fixed Hammersley set, so the image is smooth, not
// noisy), each direction read from the prefiltered map at the roughness whose lobe covers that
// sample's share of solid angle, and weighted as the reference weighs it: F(V.H) G2 / G1. The split
// sum assumes N = V = R; the samples follow the lobe where it stretches and meets the horizon.
// C++ twin: renderer/math/sampled_specular.h; docs/ibl.md has the measurements.
#include "common/brdf.glsl"
#include "common/anisotropic_brdf.glsl"
#include "common/layered_brdf.glsl"
#include "common/sampling.glsl"

#if defined(SAMPLED_SPECULAR_IBL) && defined(USE_IBL)

// 16 taps left 12 % RMS on sunset.exr's copper at roughness 0.5, 32 taps 4 %, 64 taps 2.4 %.
const uint SAMPLED_SPECULAR_TAPS = 64u;

struct SampledSpecular {
    vec3 radiance; // the single-scattering lobe's reflected radiance (F included)
    float albedo;  // the white lobe's albedo by the same samples (G2 / G1 each)
};

// The perceptual roughness of the prefiltered lobe standing for one of `taps` samples drawn with
// visible-normal density G1 D / (4 NdotV): a GGX lobe about its centre holds 1 / (4 pi alpha_s^2) per
// steradian, the sample 1 / (taps pdf) steradians. D's 1 / (pi at ab q^2) is written out (q the
// quadratic form of H), never D itself, which overflows near a mirror.
float sampledSpecularTapRoughness(vec3 h, float at, float ab, float NdotV, float g1, float taps)
{
    float q = h.x * h.x / (at * at) + h.y * h.y / (ab * ab) + h.z * h.z;
    float footprintA2 = NdotV * at * ab * q * q / (taps * g1);
    return clamp(sqrt(sqrt(footprintA2)), 0.0, 1.0);
}

// t, b, N: the lobe's frame (its tangent along the anisotropy, or any for an isotropic lobe);
// at, ab: its alphas along t and b.
SampledSpecular sampledSpecularIbl(vec3 N, vec3 t, vec3 b, vec3 V, float NdotV, float perceptualRoughness, float at,
                                   float ab, vec3 f0, vec3 f90)
{
    // Unit even where N.V was clamped (a normal map turning N away from V).
    vec3 ve = normalize(vec3(dot(V, t), dot(V, b), NdotV));
    bool isotropic = at == ab;
    float k = smithKIbl(perceptualRoughness);
    float g1 = isotropic ? smithG1Ggx(NdotV, at) : smithG1GgxAnisotropic(NdotV, ve.x, ve.y, at, ab);
    SampledSpecular s;
    s.radiance = vec3(0.0);
    s.albedo = 0.0;
    for (uint i = 0u; i < SAMPLED_SPECULAR_TAPS; ++i) {
        vec3 h = sampleGgxVisibleNormalAnisotropic(ve, at, ab, hammersley(i, SAMPLED_SPECULAR_TAPS));
        vec3 l = reflect(-ve, h);
        if (l.z <= 0.0)
            continue;
        // G2 / G1: the isotropic lobe as the split sum's LUT and the reference (Smith-Schlick, k = alpha / 2),
        // the anisotropic one height-correlated (docs/lobe-anisotropy.md).
        float g2 = isotropic ? geometrySmith(NdotV, l.z, k)
                             : 4.0 * l.z * NdotV * visibilityGgxAnisotropic(l.z, NdotV, ve.x, ve.y, l.x, l.y, at, ab);
        float weight = g2 / g1;
        float lobe = sampledSpecularTapRoughness(h, at, ab, NdotV, g1, float(SAMPLED_SPECULAR_TAPS));
        s.radiance += iblPrefiltered(l.x * t + l.y * b + l.z * N, lobe) *
                      (fresnelSchlick90(clamp(dot(ve, h), 0.0, 1.0), f0, f90) * weight);
        s.albedo += weight;
    }
    s.radiance /= float(SAMPLED_SPECULAR_TAPS);
    s.albedo /= float(SAMPLED_SPECULAR_TAPS);
    return s;
}

// The white sheen lobe's reflected radiance (KHR_materials_sheen's Charlie lobe, times NdotL, before its
// 1 / max(E, 1)) by the same 64 taps, cosine-distributed over the hemisphere (the lobe spans it), each
// read at the roughness covering 1 / (64 pdf), pdf = NdotL / pi. In place of the irradiance around the
// lobe's dominant direction times its albedo.
vec3 sampledSheenIbl(vec3 N, vec3 t, vec3 b, vec3 V, float sheenRoughness)
{
    vec3 sum = vec3(0.0);
    for (uint i = 0u; i < SAMPLED_SPECULAR_TAPS; ++i) {
        vec2 xi = hammersley(i, SAMPLED_SPECULAR_TAPS);
        float r = sqrt(xi.x), phi = TWO_PI * xi.y;
        vec3 l = vec3(r * cos(phi), r * sin(phi), sqrt(max(1.0 - xi.x, 0.0)));
        if (l.z <= 0.0)
            continue;
        vec3 L = l.x * t + l.y * b + l.z * N;
        float footprintA2 = 1.0 / (4.0 * float(SAMPLED_SPECULAR_TAPS) * l.z);
        sum += iblPrefiltered(L, clamp(sqrt(sqrt(footprintA2)), 0.0, 1.0)) *
               (sheenBrdfCosine(sheenRoughness, N, V, L) * PI / l.z);
    }
    return sum / float(SAMPLED_SPECULAR_TAPS);
}

// An isotropic lobe's frame: its tangent toward V, so every pixel sees the sample set the same way
// round its view and the image has no seams where a fixed basis would turn.
void sampledSpecularViewFrame(vec3 N, vec3 V, out vec3 t, out vec3 b)
{
    t = V - N * dot(N, V);
    if (dot(t, t) > 1e-8) {
        t = normalize(t);
        b = cross(N, t);
    } else {
        orthonormalBasis(N, t, b);
    }
}

#endif
