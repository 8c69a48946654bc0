#pragma once
// Where the split sum's prefiltered lookup faces (docs/ibl.md, "The lookup"): the prefilter is baked
// with N = V = R, but away from normal incidence a GGX lobe is cut by the horizon and weighted by
// N.L, so its light comes from nearer the normal than R; at roughness 1 the lobe's centroid is N
// itself. The lookup uses normalize(mix(R, N, t)), with t the mix that points at the centroid of
// f cos over L (the image-based Smith k = alpha / 2, F = 1): the direction that is exact for every
// linear environment a + b dot(d, w). Fresnel moves it: the lobe is F0 (1 - Fc) + F90 Fc times f cos
// (Fc = (1 - V.H)^5), and the Fc part, strongest at grazing half vectors, lies nearer R (beyond it
// at steep views). So each part has its mix, tA and tB, tabulated beside the BRDF LUT's A and B
// (channels b and a, same layout, the same fetch), and a material's t is their mean weighted by
// F0 A and F90 B (shaders/pbr/ibl.glsl, specularDominantDirection()).

#include <glm/glm.hpp>

#include <vector>

namespace lookbench {

// The centroids of the two parts of the lobe, unnormalised (the A part's weight 1 - Fc, the B part's
// Fc), in the frame N = +Z, V in the xz plane toward +x, from `samples` Hammersley visible-normal
// samples (the LUT's estimator). NdotV is clamped to [1e-4, 1]. The lobe of a material is
// F0 a + F90 b.
struct SpecularLobeMoments {
    glm::dvec3 a{0.0}, b{0.0};
};
SpecularLobeMoments integrateSpecularLobeMoments(double NdotV, double roughness, unsigned samples);

// The mix t for which normalize(mix(R, N, t)) points along `centroid` (a vector in that frame).
// Clamped to [-2, 1]: below 0 the centroid lies beyond R, away from N.
double dominantMixToward(const glm::dvec3& centroid, double NdotV);

// The table in the BRDF LUT's GPU layout (s = NdotV, t = roughness, texel centres): index
// (y * size + x) * 2 holds tA, + 1 holds tB. Uses all cores.
std::vector<float> computeSpecularDominantTable(int size, unsigned samples);

// A material's mix from the two parts' (C++ twin of the shader's): their mean weighted by F0 A and
// F90 B (A, B: the LUT's scale and bias).
inline double specularDominantMix(double tA, double tB, double A, double B, double f0, double f90)
{
    const double wa = f0 * A, wb = f90 * B;
    return wa + wb > 1e-6 ? (wa * tA + wb * tB) / (wa + wb) : tA;
}

// C++ twin of specularDominantDirection() in shaders/pbr/ibl.glsl.
inline glm::dvec3 specularDominantDirection(const glm::dvec3& N, const glm::dvec3& R, double t)
{
    return glm::normalize(glm::mix(R, N, t));
}

} // namespace lookbench
