#pragma once
// Microfacet BRDF pieces, in double precision for the references. GLSL twin: shaders/common/brdf.glsl,
// same function names; keep the two in step.

#include "math/constants.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>

namespace lookbench::brdf {

// GGX / Trowbridge-Reitz normal distribution, alpha = roughness^2 (Walter et al. 2007).
// (a2 - 1) is written as (a - 1)(a + 1) for accuracy when alpha is near 1.
inline double distributionGgx(double NdotH, double alpha)
{
    const double a2 = alpha * alpha;
    const double d = NdotH * NdotH * (alpha - 1.0) * (alpha + 1.0) + 1.0;
    return a2 / (kPi * d * d);
}

// Schlick-GGX geometry term for one direction with remapping k.
inline double geometrySchlickGgx(double NdotX, double k)
{
    return NdotX / (NdotX * (1.0 - k) + k);
}

// k for image-based lighting (Karis 2013): alpha / 2.
inline double smithKIbl(double roughness) { return roughness * roughness * 0.5; }
// k for punctual lights (Karis 2013): (r + 1)^2 / 8.
inline double smithKDirect(double roughness) { return (roughness + 1.0) * (roughness + 1.0) / 8.0; }

inline double geometrySmith(double NdotV, double NdotL, double k)
{
    return geometrySchlickGgx(NdotV, k) * geometrySchlickGgx(NdotL, k);
}

// Fresnel-Schlick (Schlick 1994).
inline glm::dvec3 fresnelSchlick(double cosTheta, const glm::dvec3& F0)
{
    const double f = std::pow(std::clamp(1.0 - cosTheta, 0.0, 1.0), 5.0);
    return F0 + (glm::dvec3(1.0) - F0) * f;
}

} // namespace lookbench::brdf
