#pragma once
// Contact lighting from the preview sphere (issue 22): the cosine-weighted fraction of a receiver's
// sky that a sphere hides, the form factor from a surface element to a sphere,
//   F = cos(theta) (R / d)^2,
// theta the angle between the receiver's normal and the direction to the centre, d the distance.
// Exact while the sphere lies wholly above the receiver's horizon (theta <= pi/2 - asin(R / d)),
// which holds for every ground point when the sphere is above the ground: there it is
// R^2 h / d^3. Beyond that the clamped cos(theta) is an approximation (the sphere straddles the
// horizon). C++ twin of sphereOcclusion() in shaders/pbr/contact_occlusion.glsl.

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>

namespace lookbench::math {

inline double sphereOcclusion(const glm::dvec3& position, const glm::dvec3& normal, const glm::dvec3& centre,
                              double radius)
{
    const glm::dvec3 toCentre = centre - position;
    const double d2 = glm::dot(toCentre, toCentre);
    if (d2 <= radius * radius)
        return 0.0; // on (or in) the sphere: it does not occlude its own surface
    const double cosTheta = std::max(glm::dot(normal, toCentre) / std::sqrt(d2), 0.0);
    return std::min(cosTheta * radius * radius / d2, 1.0);
}

} // namespace lookbench::math
