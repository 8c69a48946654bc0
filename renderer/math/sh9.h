#pragma once
// Order-2 real spherical harmonics (9 coefficients) for diffuse irradiance (Ramamoorthi & Hanrahan
// 2001). shaders/ibl/sh9.glsl is the GLSL twin of sh9Basis. Coefficient order: (l, m) = (0,0), (1,-1), (1,0),
// (1,1), (2,-2), (2,-1), (2,0), (2,1), (2,2), with x, y, z the direction's world components.

#include <glm/glm.hpp>

#include <array>

namespace lookbench {

using Sh9 = std::array<glm::dvec3, 9>;

std::array<double, 9> sh9Basis(const glm::dvec3& d);

// Turns radiance coefficients into coefficients of E(n) / pi: band l is scaled by A_l / pi with
// the cosine-lobe factors A_0 = pi, A_1 = 2 pi / 3, A_2 = pi / 4.
Sh9 sh9RadianceToIrradianceOverPi(const Sh9& radiance);

glm::dvec3 sh9Evaluate(const Sh9& coefficients, const glm::dvec3& d);

} // namespace lookbench
