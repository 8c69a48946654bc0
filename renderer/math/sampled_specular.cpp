#include "math/sampled_specular.h"

#include "math/anisotropic_brdf.h"
#include "math/brdf.h"
#include "math/brdf_lut_reference.h"
#include "math/constants.h"
#include "math/layered_brdf.h"
#include "math/sampling.h"

#include <algorithm>
#include <cmath>

namespace lookbench {

double sampledSpecularTapRoughness(const glm::dvec3& h, double at, double ab, double NdotV, double g1, double taps)
{
    const double q = h.x * h.x / (at * at) + h.y * h.y / (ab * ab) + h.z * h.z;
    const double footprintA2 = NdotV * at * ab * q * q / (taps * g1);
    return std::clamp(std::sqrt(std::sqrt(footprintA2)), 0.0, 1.0);
}

SampledSpecular sampledSpecularIbl(const glm::dvec3& N, const glm::dvec3& t, const glm::dvec3& b, const glm::dvec3& V,
                                   double NdotV, double perceptualRoughness, double at, double ab, const glm::dvec3& f0,
                                   const glm::dvec3& f90, const PrefilteredLookup& prefiltered)
{
    // Unit even where N.V was clamped (a normal map turning N away from V).
    const glm::dvec3 ve = glm::normalize(glm::dvec3(glm::dot(V, t), glm::dot(V, b), NdotV));
    const bool isotropic = at == ab;
    const double k = brdf::smithKIbl(perceptualRoughness);
    const double g1 = isotropic ? smithG1Ggx(NdotV, at) : brdf::smithG1GgxAnisotropic(NdotV, ve.x, ve.y, at, ab);
    SampledSpecular s;
    for (unsigned i = 0; i < kSampledSpecularTaps; ++i) {
        const glm::dvec3 h =
            brdf::sampleGgxVisibleNormalAnisotropic(ve, at, ab, sampling::hammersley(i, kSampledSpecularTaps));
        const glm::dvec3 l = glm::reflect(-ve, h);
        if (l.z <= 0.0)
            continue;
        const double g2 =
            isotropic ? brdf::geometrySmith(NdotV, l.z, k)
                      : 4.0 * l.z * NdotV * brdf::visibilityGgxAnisotropic(l.z, NdotV, ve.x, ve.y, l.x, l.y, at, ab);
        const double weight = g2 / g1;
        const double lobe = sampledSpecularTapRoughness(h, at, ab, NdotV, g1, double(kSampledSpecularTaps));
        const glm::dvec3 F = brdf::fresnelSchlick90(std::clamp(glm::dot(ve, h), 0.0, 1.0), f0, f90);
        s.radiance += prefiltered(l.x * t + l.y * b + l.z * N, lobe) * F * weight;
        s.albedo += weight;
    }
    s.radiance /= double(kSampledSpecularTaps);
    s.albedo /= double(kSampledSpecularTaps);
    return s;
}

glm::dvec3 sampledSheenIbl(const glm::dvec3& N, const glm::dvec3& t, const glm::dvec3& b, const glm::dvec3& V,
                           double sheenRoughness, const PrefilteredLookup& prefiltered)
{
    glm::dvec3 sum(0.0);
    for (unsigned i = 0; i < kSampledSpecularTaps; ++i) {
        const glm::dvec2 xi = sampling::hammersley(i, kSampledSpecularTaps);
        const double r = std::sqrt(xi.x), phi = kTwoPi * xi.y;
        const glm::dvec3 l(r * std::cos(phi), r * std::sin(phi), std::sqrt(std::max(1.0 - xi.x, 0.0)));
        if (l.z <= 0.0)
            continue;
        const glm::dvec3 L = l.x * t + l.y * b + l.z * N;
        const double footprintA2 = 1.0 / (4.0 * double(kSampledSpecularTaps) * l.z);
        sum += prefiltered(L, std::clamp(std::sqrt(std::sqrt(footprintA2)), 0.0, 1.0)) *
               (brdf::sheenBrdfCosine(sheenRoughness, N, V, L) * kPi / l.z);
    }
    return sum / double(kSampledSpecularTaps);
}

void sampledSpecularViewFrame(const glm::dvec3& N, const glm::dvec3& V, glm::dvec3* t, glm::dvec3* b)
{
    const glm::dvec3 tangent = V - N * glm::dot(N, V);
    if (glm::dot(tangent, tangent) > 1e-8) {
        *t = glm::normalize(tangent);
        *b = glm::cross(N, *t);
    } else {
        sampling::orthonormalBasis(N, t, b);
    }
}

} // namespace lookbench
