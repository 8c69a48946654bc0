#include "math/reference_sampling.h"

#include "math/brdf.h"
#include "math/constants.h"

#include <algorithm>
#include <cmath>

namespace lookbench::reference {

glm::dvec3 referenceBrdfCosine(const ReferenceSurface& s, const glm::dvec3& N, const glm::dvec3& V,
                               const glm::dvec3& L)
{
    const double NdotL = glm::dot(N, L);
    if (NdotL <= 0.0)
        return glm::dvec3(0.0);
    const double NdotV = std::clamp(glm::dot(N, V), 1e-4, 1.0);
    const glm::dvec3 H = glm::normalize(L + V);
    const double NdotH = std::clamp(glm::dot(N, H), 0.0, 1.0);
    const double VdotH = std::clamp(glm::dot(V, H), 0.0, 1.0);
    const double alpha = s.perceptualRoughness * s.perceptualRoughness;
    const double D = brdf::distributionGgx(NdotH, alpha);
    const double G = brdf::geometrySmith(NdotV, NdotL, brdf::smithKIbl(s.perceptualRoughness));
    const glm::dvec3 F = brdf::fresnelSchlick(VdotH, s.f0);
    const glm::dvec3 specular = D * G * F / (4.0 * NdotV * NdotL) * s.specularCompensation;
    const glm::dvec3 diffuse = (glm::dvec3(1.0) - F) * s.diffuseColor * kInvPi;
    return (specular + diffuse) * NdotL;
}

std::uint32_t pcgHash(std::uint32_t v)
{
    const std::uint32_t state = v * 747796405u + 2891336453u;
    const std::uint32_t word = ((state >> ((state >> 28u) + 4u)) ^ state) * 277803737u;
    return (word >> 22u) ^ word;
}

glm::dvec2 cranleyPattersonRotation(std::uint32_t pixelX, std::uint32_t pixelY, std::uint32_t frame)
{
    const std::uint32_t h = pcgHash(pixelX + pcgHash(pixelY + pcgHash(frame)));
    const std::uint32_t h2 = pcgHash(h ^ 0x9E3779B9u);
    return glm::dvec2(double(h >> 8u), double(h2 >> 8u)) * (1.0 / 16777216.0);
}

glm::dvec3 cosineSampleHemisphere(const glm::dvec2& xi)
{
    const double r = std::sqrt(xi.x);
    const double phi = kTwoPi * xi.y;
    return {r * std::cos(phi), r * std::sin(phi), std::sqrt(std::max(1.0 - xi.x, 0.0))};
}

} // namespace lookbench::reference
