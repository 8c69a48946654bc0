#pragma once
// C++ twin of the reference mode's estimator pieces (shaders/reference/environment_estimator.glsl and
// random.glsl, same function names), in double precision for the tests: the reference BRDF, the
// visible-normal and cosine samplers and the per-pixel rotation. Plain math, no GL. (The shader adds a
// third technique, environment importance sampling, under MIS; math/reference_environment_sampling.h.)
//
// The reference BRDF (the punctual path's Cook-Torrance with the image-based G remapping):
//   f(v, l) = D G F / (4 NdotV NdotL) * compensation + (1 - F(VdotH)) diffuseColor / pi,
// D = GGX(alpha = r^2), G = Smith-Schlick-GGX with k = alpha / 2, F = Fresnel-Schlick(VdotH, f0).

#include "math/brdf_lut_reference.h"

#include <glm/glm.hpp>

#include <cstdint>

namespace lookbench::reference {

struct ReferenceSurface {
    glm::dvec3 f0{0.04};
    glm::dvec3 diffuseColor{0.0};
    double perceptualRoughness = 0.5; // already clamped to the shading minimum (0.03)
    glm::dvec3 specularCompensation{1.0}; // 1 + f0 (1 / Ess - 1) with multiple scattering, else 1
};

// f(v, l) * NdotL; 0 below either horizon. N, V, L unit, world space.
glm::dvec3 referenceBrdfCosine(const ReferenceSurface& s, const glm::dvec3& N, const glm::dvec3& V,
                               const glm::dvec3& L);

// PCG hash (Jarzynski & Olano 2020) and the per-pixel, per-frame Cranley-Patterson offset in [0, 1)^2.
std::uint32_t pcgHash(std::uint32_t v);
glm::dvec2 cranleyPattersonRotation(std::uint32_t pixelX, std::uint32_t pixelY, std::uint32_t frame);

// The GGX visible-normal sampling and exact Smith G1 are the BRDF LUT reference's own
// (math/brdf_lut_reference.h): one implementation for both CPU twins.
glm::dvec3 cosineSampleHemisphere(const glm::dvec2& xi);

// The BRDF-sampling estimator for one pixel (no AO, no transmission, no MIS): `count` rotated
// Hammersley points, each one visible-normal specular and one cosine diffuse direction, each lobe
// weighted by its own pdf (F G / G1 and (1 - F) diffuseColor). radiance(worldDir).
template <typename Radiance>
glm::dvec3 estimateEnvironmentLighting(const ReferenceSurface& s, const glm::dvec3& N, const glm::dvec3& V,
                                       unsigned count, const glm::dvec2& rotation, Radiance&& radiance);

} // namespace lookbench::reference

#include "math/reference_sampling_impl.h"
