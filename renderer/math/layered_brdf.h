#pragma once
// CPU reference of the layered lobes (docs/lobe-clearcoat.md, lobe-sheen.md, lobe-specular.md), in
// double precision for the tests. GLSL twins: shaders/common/layered_brdf.glsl (same function names)
// and shaders/reference/layered_bsdf.glsl. The layering is the glTF one (KHR_materials_clearcoat,
// KHR_materials_sheen, KHR_materials_specular; the Khronos Sample Viewer's order):
//   f = coat f_coat + (1 - coat E_coat(NcdotV)) (f_sheen + (1 - max(sheenColor) min(E_sheen(NdotV), 1)) f_base)
// with f_coat a white GGX lobe with Fresnel-Schlick of IOR 1.5 (F0 = 0.04) about the coat normal Nc,
// E_coat its directional albedo (F0 A + B of the BRDF LUT: for a smooth coat this is glTF's
// F_coat(NdotV); for a rough one it is what the coat really reflects, OpenPBR's albedo scaling, so a
// white furnace stays 1 instead of losing up to 40 % at grazing), f_sheen = sheenColor D_charlie
// V_neubelt / max(E_sheen, 1) (the Charlie lobe with the Neubelt visibility reflects more than it
// receives at grazing for low roughness: where its albedo passes 1 it is scaled back to 1;
// docs/lobe-sheen.md has the figures).
// Energy: each layer passes on at most what it does not reflect, so the sum never exceeds 1 in a
// white furnace (tests/math/test_layered_brdf.cpp checks it).

#include "math/reference_sampling.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <vector>

namespace lookbench::brdf {

// The coat's Fresnel at normal incidence: IOR 1.5 in air, as glTF fixes it.
constexpr double kClearcoatF0 = 0.04;
// Sheen roughness is clamped here: D_charlie = (2 + 1/a) sin^(1/a) / 2pi degenerates into a ring at
// the horizon as a -> 0 (Filament clamps the same way).
constexpr double kMinSheenRoughness = 0.07;

// KHR_materials_specular: the dielectric's F0 = min(((n - 1) / (n + 1))^2 specularColor, 1) * weight
// and F90 = weight. Metals keep F0 = baseColor, F90 = 1.
struct DielectricSpecular {
    glm::dvec3 f0{0.04};
    double f90 = 1.0;
};
DielectricSpecular dielectricSpecular(double ior, double weight, const glm::dvec3& color);

// Fresnel-Schlick with a general F90: F0 + (F90 - F0) (1 - cos)^5.
glm::dvec3 fresnelSchlick90(double cosTheta, const glm::dvec3& F0, const glm::dvec3& F90);

// Estevez & Kulla 2017 ("Production Friendly Microfacet Sheen BRDF"): the Charlie distribution,
// alpha = sheen roughness^2.
double distributionCharlie(double NdotH, double alpha);
// Neubelt & Pettineo 2013's visibility, 1 / (4 (NdotL + NdotV - NdotL NdotV)) (the glTF spec's cheap choice).
double visibilityNeubelt(double NdotL, double NdotV);

// Sheen BRDF times NdotL for white sheen colour, perceptual roughness r (clamped to kMinSheenRoughness).
double sheenBrdfCosine(double r, const glm::dvec3& N, const glm::dvec3& V, const glm::dvec3& L);
// Directional albedo E(NdotV, r) = integral of sheenBrdfCosine over the hemisphere, by the midpoint
// rule on a steps x steps grid of (theta_L, phi_L in [0, pi], mirrored). Not Monte Carlo: at low
// roughness the lobe is a thin ridge near the horizon, where cosine samples are rare; the grid
// converges as 1 / steps^2 (docs/lobe-sheen.md gives its error at the 48 steps the table uses).
double integrateSheenAlbedo(double NdotV, double r, int steps);
// One pass of the same grid: the albedo (integrateSheenAlbedo's, the same sum) and the integral of L
// times sheenBrdfCosine, the lobe's centroid unnormalised, in the frame N = +Z, V in the xz plane
// toward +x (y is 0: the lobe is symmetric about that plane).
struct SheenMoments {
    double albedo = 0.0;
    glm::dvec3 centroid{0.0};
};
SheenMoments integrateSheenMoments(double NdotV, double r, int steps);
// The sheen lobe's scale 1 / max(E, 1): a lobe whose albedo passes 1 is brought back to 1.
inline double sheenNormalisation(double sheenAlbedo) { return 1.0 / std::max(sheenAlbedo, 1.0); }

// The sheen tables the GPU samples (ibl/sheen_lut.h): size x size, s = NdotV, t = sheen roughness,
// texel centres as the BRDF LUT (brdfLutNdotV / brdfLutRoughness); index y * size + x. Per texel the
// albedo E and the sine of the lobe centroid's angle (math/sheen_dominant_direction.h), from one
// pass of a steps x steps grid, rows on all cores.
constexpr int kSheenLutSize = 32;
constexpr int kSheenLutSteps = 48;
struct SheenLutTables {
    std::vector<float> albedo, directionSine;
};
SheenLutTables computeSheenLutTables(int size, int steps);
// Bilinear lookup of such a table at (NdotV, r), as the GPU's linear filter with clamp to edge does.
double sampleSheenLut(const std::vector<float>& table, int size, double NdotV, double r);

// GGX coat lobe (white, F = Fresnel-Schlick(VdotH, 0.04)) times NdotL, with Smith-Schlick G of
// remapping k (smithKIbl for the environment, smithKDirect for lights).
double clearcoatBrdfCosine(double perceptualRoughness, double k, const glm::dvec3& Nc, const glm::dvec3& V,
                           const glm::dvec3& L);

struct LayeredSurface {
    reference::ReferenceSurface base; // f0 from dielectricSpecular (or baseColor for metals), diffuse
    glm::dvec3 f90{1.0};              // of the base specular (KHR_materials_specular)
    double clearcoat = 0.0;
    double clearcoatRoughness = 0.0;  // perceptual, clamped to the shading minimum
    glm::dvec3 sheenColor{0.0};
    double sheenRoughness = kMinSheenRoughness;
};

// The coat's directional albedo E_coat = F0 A + B at the coat's roughness (the BRDF LUT's integral,
// `samples` visible normals): what the coat reflects of a white furnace, and takes from below.
double clearcoatAlbedo(double NcdotV, double perceptualRoughness, unsigned samples = 1024);

// The whole layered BRDF times NdotL (the formula at the top): base reference BRDF with F90, sheen
// and coat. N: shading normal of the base, Nc: the coat's normal. sheenAlbedo: E_sheen(NdotV, r)
// (raw, may pass 1); coatAlbedo: E_coat(NcdotV).
glm::dvec3 layeredBrdfCosine(const LayeredSurface& s, double sheenAlbedo, double coatAlbedo, const glm::dvec3& N,
                             const glm::dvec3& Nc, const glm::dvec3& V, const glm::dvec3& L);

// The real-time base's directional albedo (shaders/pbr/multiscatter.glsl splitSumWeights with
// multiple scattering): FssEss + FmsEms + (1 - FssEss - FmsEms) diffuseColor, from the BRDF LUT's
// integral at (NdotV, roughness). A white base gives 1 by construction.
glm::dvec3 splitSumBaseAlbedo(const LayeredSurface& s, double NdotV);

// The layered stack's white-furnace albedo at NdotV with N = Nc: the coat's lobe integrated by
// `samples` GGX half vectors and the sheen's by a 256^2 quadrature (the true lobes), weighted by the
// albedos the real-time path reads from its tables (sheenLutAlbedo: the sheen table's E; the coat's
// from clearcoatAlbedo), over the real-time base's albedo: the energy balance the GPU furnace sees.
glm::dvec3 layeredFurnaceAlbedo(const LayeredSurface& s, double NdotV, double sheenLutAlbedo, unsigned samples);

} // namespace lookbench::brdf
