#pragma once
// Low-discrepancy sequences and GGX importance sampling. GLSL twin: shaders/common/sampling.glsl, same names.

#include "math/constants.h"

#include <glm/glm.hpp>

#include <cmath>
#include <cstdint>

namespace lookbench::sampling {

// Van der Corput radical inverse in base 2 (bit reversal).
inline double radicalInverse(std::uint32_t bits)
{
    bits = (bits << 16u) | (bits >> 16u);
    bits = ((bits & 0x55555555u) << 1u) | ((bits & 0xAAAAAAAAu) >> 1u);
    bits = ((bits & 0x33333333u) << 2u) | ((bits & 0xCCCCCCCCu) >> 2u);
    bits = ((bits & 0x0F0F0F0Fu) << 4u) | ((bits & 0xF0F0F0F0u) >> 4u);
    bits = ((bits & 0x00FF00FFu) << 8u) | ((bits & 0xFF00FF00u) >> 8u);
    return double(bits) * 2.3283064365386963e-10; // / 2^32
}

// Point i of an n-point Hammersley set in [0, 1)^2, offset to the centre of its stratum in x.
inline glm::dvec2 hammersley(std::uint32_t i, std::uint32_t n)
{
    return {(double(i) + 0.5) / double(n), radicalInverse(i)};
}

// A half vector of the GGX distribution around +Z (tangent space) for a uniform xi; its pdf over
// half vectors is D(h) * cos(theta_h). cos(theta_h)^2 = (1 - x) / (1 + (alpha^2 - 1) x).
inline glm::dvec3 importanceSampleGgx(const glm::dvec2& xi, double alpha)
{
    const double phi = kTwoPi * xi.y;
    const double cos2 = (1.0 - xi.x) / (1.0 + (alpha - 1.0) * (alpha + 1.0) * xi.x);
    const double cosTheta = std::sqrt(std::max(cos2, 0.0));
    const double sinTheta = std::sqrt(std::max(1.0 - cos2, 0.0));
    return {sinTheta * std::cos(phi), sinTheta * std::sin(phi), cosTheta};
}

// An orthonormal basis around unit n (Duff et al. 2017, branchless, no singularity at n = +-Y or +-Z).
inline void orthonormalBasis(const glm::dvec3& n, glm::dvec3* t, glm::dvec3* b)
{
    const double sign = std::copysign(1.0, n.z);
    const double a = -1.0 / (sign + n.z);
    const double c = n.x * n.y * a;
    *t = {1.0 + sign * n.x * n.x * a, sign * c, -sign * n.x};
    *b = {c, sign + n.y * n.y * a, -n.y};
}

} // namespace lookbench::sampling
