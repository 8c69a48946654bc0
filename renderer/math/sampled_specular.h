#pragma once
// The environment's specular lobe by filtered importance sampling (RenderOptions::sampledSpecular;
// Colbert & Krivanek 2007): the true lobe's visible normals at V, one fixed Hammersley set of
// kSampledSpecularTaps, each direction read from the prefiltered map at the roughness whose GGX lobe
// covers that sample's share of solid angle, weighted F(V.H) G2 / G1 as the reference weighs it.
// GLSL twin: shaders/pbr/sampled_specular.glsl, same names; docs/ibl.md has the measurements.

#include <glm/glm.hpp>

#include <functional>

namespace lookbench {

constexpr unsigned kSampledSpecularTaps = 64;

// The prefiltered map: radiance around a world direction for a lobe of this perceptual roughness.
using PrefilteredLookup = std::function<glm::dvec3(const glm::dvec3& direction, double perceptualRoughness)>;

struct SampledSpecular {
    glm::dvec3 radiance{0.0}; // the single-scattering lobe's reflected radiance (F included)
    double albedo = 0.0;      // the white lobe's albedo by the same samples (G2 / G1 each)
};

// The perceptual roughness of the prefiltered lobe that stands for one of `taps` samples at frame-space
// half vector h: a GGX lobe holds 1 / (4 pi alpha_s^2) per steradian about its centre, the sample
// 1 / (taps pdf) steradians, pdf = G1 D / (4 NdotV). Clamped to [0, 1].
double sampledSpecularTapRoughness(const glm::dvec3& h, double at, double ab, double NdotV, double g1, double taps);

// N, t, b: the lobe's frame; at, ab: its alphas along t and b (equal: the isotropic lobe with the
// Smith-Schlick G of k = alpha / 2; else the height-correlated anisotropic Smith).
SampledSpecular sampledSpecularIbl(const glm::dvec3& N, const glm::dvec3& t, const glm::dvec3& b, const glm::dvec3& V,
                                   double NdotV, double perceptualRoughness, double at, double ab, const glm::dvec3& f0,
                                   const glm::dvec3& f90, const PrefilteredLookup& prefiltered);

// The white sheen lobe's reflected radiance (the Charlie lobe times NdotL, before its 1 / max(E, 1)) by
// kSampledSpecularTaps cosine-distributed taps in the frame N, t, b, each read at the roughness covering
// 1 / (taps pdf), pdf = NdotL / pi.
glm::dvec3 sampledSheenIbl(const glm::dvec3& N, const glm::dvec3& t, const glm::dvec3& b, const glm::dvec3& V,
                           double sheenRoughness, const PrefilteredLookup& prefiltered);

// An isotropic lobe's frame: its tangent toward V (any basis where V is along N).
void sampledSpecularViewFrame(const glm::dvec3& N, const glm::dvec3& V, glm::dvec3* t, glm::dvec3* b);

} // namespace lookbench
