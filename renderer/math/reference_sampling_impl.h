#pragma once
// Template part of reference_sampling.h (the estimator loop, radiance passed as a callable).

#include "math/brdf.h"
#include "math/sampling.h"

#include <algorithm>
#include <cmath>

namespace lookbench::reference {

template <typename Radiance>
glm::dvec3 estimateEnvironmentLighting(const ReferenceSurface& s, const glm::dvec3& N, const glm::dvec3& V,
                                       unsigned count, const glm::dvec2& rotation, Radiance&& radiance)
{
    glm::dvec3 t, b;
    sampling::orthonormalBasis(N, &t, &b);
    const double NdotV = std::clamp(glm::dot(N, V), 1e-4, 1.0);
    const glm::dvec3 ve(glm::dot(V, t), glm::dot(V, b), NdotV);
    const double alpha = s.perceptualRoughness * s.perceptualRoughness;
    const double k = brdf::smithKIbl(s.perceptualRoughness);
    glm::dvec3 specular(0.0), diffuse(0.0);
    count = std::max(count, 1u);
    for (unsigned i = 0; i < count; ++i) {
        const glm::dvec2 xi = glm::fract(sampling::hammersley(i, count) + rotation);
        const glm::dvec3 h = sampleGgxVisibleNormal(ve, alpha, xi);
        const glm::dvec3 H = h.x * t + h.y * b + h.z * N;
        const glm::dvec3 L = glm::reflect(-V, H);
        const double NdotL = glm::dot(N, L);
        if (NdotL > 0.0) {
            const double VdotH = std::clamp(glm::dot(V, H), 0.0, 1.0);
            const double w = brdf::geometrySmith(NdotV, NdotL, k) / smithG1Ggx(NdotV, alpha);
            specular += radiance(L) * brdf::fresnelSchlick(VdotH, s.f0) * w;
        }
        const glm::dvec3 l = cosineSampleHemisphere(xi);
        const glm::dvec3 Ld = l.x * t + l.y * b + l.z * N;
        const glm::dvec3 Hd = glm::normalize(Ld + V);
        diffuse += radiance(Ld) * (glm::dvec3(1.0) - brdf::fresnelSchlick(std::clamp(glm::dot(V, Hd), 0.0, 1.0), s.f0));
    }
    return (specular * s.specularCompensation + diffuse * s.diffuseColor) / double(count);
}

} // namespace lookbench::reference
