#pragma once
// CPU reference of the anisotropic specular lobe (KHR_materials_anisotropy, docs/lobe-anisotropy.md),
// in double precision for the tests. GLSL twins: shaders/common/anisotropic_brdf.glsl (same function
// names), shaders/pbr/anisotropy.glsl (the real-time lobe) and the reference mode's estimator.
//   alpha_t = mix(alpha, 1, strength^2), alpha_b = alpha           (alpha = perceptual roughness^2)
//   D = 1 / (pi at ab ((TdotH / at)^2 + (BdotH / ab)^2 + NdotH^2)^2)           (anisotropic GGX)
//   V = 0.5 / (NdotL |(at TdotV, ab BdotV, NdotV)| + NdotV |(at TdotL, ab BdotL, NdotL)|)
//       (height-correlated Smith, Heitz 2014), f_spec = D V F
// T is the anisotropy direction: the tangent frame's T rotated by anisotropyRotation (and by the
// texture's RG direction) about N; B = N x T.

#include "math/reference_sampling.h"

#include <glm/glm.hpp>

namespace lookbench::brdf {

struct AnisotropicAlphas {
    double t = 0.0; // along the anisotropy direction (the rougher one)
    double b = 0.0; // along N x T: the material's alpha
};
// glTF's roughness pair; alpha is already clamped to the shading minimum.
AnisotropicAlphas anisotropicAlphas(double alpha, double strength);

double distributionGgxAnisotropic(double NdotH, double TdotH, double BdotH, double at, double ab);
// V = G2 / (4 NdotL NdotV) with the height-correlated anisotropic Smith G2.
double visibilityGgxAnisotropic(double NdotL, double NdotV, double TdotV, double BdotV, double TdotL, double BdotL,
                                double at, double ab);
// Exact Smith G1 of the anisotropic GGX: 2 NdotV / (NdotV + |(at TdotV, ab BdotV, NdotV)|).
double smithG1GgxAnisotropic(double NdotV, double TdotV, double BdotV, double at, double ab);

// The anisotropy frame at a pixel (orthonormal, right-handed with N). tangent / bitangent: the
// surface's tangent frame; direction: the texture's RG mapped to [-1, 1] ((1, 0) without a map),
// rotated by `rotation` radians counter-clockwise. A degenerate direction (zero texel, a tangent along
// N) falls back to any vector perpendicular to N, so the output stays finite.
struct AnisotropicFrame {
    glm::dvec3 T{1, 0, 0}, B{0, 1, 0}, N{0, 0, 1};
};
AnisotropicFrame anisotropicFrame(const glm::dvec3& N, const glm::dvec3& tangent, const glm::dvec3& bitangent,
                                  double rotation, const glm::dvec2& direction = glm::dvec2(1.0, 0.0));

// The image-based approximation (Filament, Khronos Sample Viewer): the reflection vector is bent
// toward the normal of the plane holding B and V, more as the lobe stretches:
//   n_a = (B x V) x B, bent = normalize(mix(n_a, N, (1 - strength (1 - r))^4)).
glm::dvec3 anisotropicBentNormal(const AnisotropicFrame& f, const glm::dvec3& V, double strength,
                                 double perceptualRoughness);

// The perceptual roughness whose isotropic directional albedo stands for the anisotropic lobe's in
// the BRDF LUT (energy compensation and split-sum weights): sqrt((alpha_t + alpha_b) / 2). Of the
// means tried it is closest to the true lobe's albedo (RMS difference 0.080 over NdotV >= 0.2,
// strength 0.25..1, roughness 0.03..1; the base roughness alone: 0.167; docs/lobe-anisotropy.md).
double anisotropicLutRoughness(double alpha, double strength);

struct AnisotropicSurface {
    reference::ReferenceSurface base; // f0, diffuseColor, perceptualRoughness, specularCompensation
    glm::dvec3 f90{1.0};
    double strength = 0.0;
    AnisotropicFrame frame;
};

// The punctual path's whole BRDF times NdotL with the anisotropic lobe (GLSL twin:
// anisotropicPunctualBrdfCosine in shaders/pbr/anisotropy.glsl): D V F compensation + (1 - F) diffuse / pi.
glm::dvec3 anisotropicPunctualBrdfCosine(const AnisotropicSurface& s, const glm::dvec3& V, const glm::dvec3& L);

// A visible normal of the anisotropic GGX for the frame-space view ve (Heitz 2018 with the stretch
// (at, ab)); pdf over half vectors = G1(v) max(0, v.h) D(h) / v.z.
glm::dvec3 sampleGgxVisibleNormalAnisotropic(const glm::dvec3& ve, double at, double ab, const glm::dvec2& xi);

// The white (F = 1) anisotropic lobe's directional albedo for the frame-space view ve, by `samples`
// visible normals (weight G2 / G1 each: exact importance sampling).
double anisotropicSpecularAlbedo(const glm::dvec3& ve, double at, double ab, unsigned samples);

// The whole surface's white-furnace albedo (the true lobe with the surface's compensation plus the
// (1 - F) diffuse, each importance sampled) for the frame-space view ve: what the reference mode
// converges to in a constant environment of radiance 1.
glm::dvec3 anisotropicFurnaceAlbedo(const AnisotropicSurface& s, const glm::dvec3& ve, unsigned samples);

} // namespace lookbench::brdf
