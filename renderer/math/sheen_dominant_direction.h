#pragma once
// Where the sheen's environment light is read (docs/lobe-sheen.md): the Charlie lobe is a ridge near
// the horizon of N (its half vectors sit near the tangent plane), tilted in the plane of N and V, so
// its light comes from around its centroid, not from around N. The lookup direction is
// sqrt(1 - s^2) N + s T, T the tangent toward V and s the sine of the centroid's angle from N (toward
// V positive; math/layered_brdf.h's quadrature), exact for the direction of every linear environment;
// tabulated beside the sheen albedo (ibl/sheen_lut.h, channel g) and read by sheenIbl() in
// shaders/pbr/layers.glsl (sheenDominantDirection, same name).

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>

namespace lookbench::brdf {

// s of a centroid (frame: N = +Z, V in the xz plane toward +x): its x over its length; 0 for none.
// The table of it is math/layered_brdf.h's computeSheenLutTables.
inline double sheenDominantSine(const glm::dvec3& centroid)
{
    const double length = glm::length(centroid);
    return length > 1e-12 ? std::clamp(centroid.x / length, -1.0, 1.0) : 0.0;
}

// Below the table's first column (NdotV 0.984, V 10.1 degrees from N) s fades to 0 with the sine of
// V's angle, as the lobe turns symmetric about N; T is then ill-defined, and a constant s would
// swing D with its rounding.
constexpr double kSheenDirectionFadeSine = 0.176;

// C++ twin of sheenDominantDirection() in shaders/pbr/layers.glsl.
inline glm::dvec3 sheenDominantDirection(const glm::dvec3& N, const glm::dvec3& V, double s)
{
    const glm::dvec3 t = V - glm::dot(N, V) * N;
    const double length = glm::length(t);
    const glm::dvec3 T = length > 1e-6 ? t / length : glm::dvec3(0.0);
    s *= std::min(length / kSheenDirectionFadeSine, 1.0);
    return glm::normalize(std::sqrt(std::max(1.0 - s * s, 0.0)) * N + s * T);
}

} // namespace lookbench::brdf
