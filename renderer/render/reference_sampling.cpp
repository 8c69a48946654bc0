#include "render/reference_sampling.h"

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

glm::dvec3 sampleGgxVisibleNormal(const glm::dvec3& ve, double alpha, const glm::dvec2& xi)
{
    const glm::dvec3 vh = glm::normalize(glm::dvec3(alpha * ve.x, alpha * ve.y, ve.z));
    const double lensq = vh.x * vh.x + vh.y * vh.y;
    const glm::dvec3 t1 = lensq > 0.0 ? glm::dvec3(-vh.y, vh.x, 0.0) / std::sqrt(lensq) : glm::dvec3(1.0, 0.0, 0.0);
    const glm::dvec3 t2 = glm::cross(vh, t1);
    const double r = std::sqrt(xi.x);
    const double phi = kTwoPi * xi.y;
    const double p1 = r * std::cos(phi);
    double p2 = r * std::sin(phi);
    const double s = 0.5 * (1.0 + vh.z);
    p2 = (1.0 - s) * std::sqrt(std::max(1.0 - p1 * p1, 0.0)) + s * p2;
    const glm::dvec3 nh = p1 * t1 + p2 * t2 + std::sqrt(std::max(0.0, 1.0 - p1 * p1 - p2 * p2)) * vh;
    return glm::normalize(glm::dvec3(alpha * nh.x, alpha * nh.y, std::max(0.0, nh.z)));
}

double smithG1Ggx(double NdotV, double alpha)
{
    const double a2 = alpha * alpha;
    return 2.0 * NdotV / (NdotV + std::sqrt(a2 + (1.0 - a2) * NdotV * NdotV));
}

glm::dvec3 cosineSampleHemisphere(const glm::dvec2& xi)
{
    const double r = std::sqrt(xi.x);
    const double phi = kTwoPi * xi.y;
    return {r * std::cos(phi), r * std::sin(phi), std::sqrt(std::max(1.0 - xi.x, 0.0))};
}

} // namespace lookbench::reference
