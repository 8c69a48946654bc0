#pragma once
// The GPU's bilinear lookup of the embedded BRDF LUT (RG, texel centres, clamped to edge), for the
// tests that compare a shaded pixel with its CPU twin.

#include <glm/glm.hpp>

namespace lookbench::test {

glm::dvec2 brdfLutAt(double NdotV, double perceptualRoughness);

} // namespace lookbench::test
