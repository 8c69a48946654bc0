#pragma once
// The GPU's bilinear lookup of the embedded BRDF LUT (texel centres, clamped to edge), for the
// tests that compare a shaded pixel with its CPU twin.

#include <glm/glm.hpp>

namespace lookbench::test {

glm::dvec2 brdfLutAt(double NdotV, double perceptualRoughness);
// The same lookup of its dominant-direction mixes (tA, tB): the texture's b and a channels.
glm::dvec2 dominantMixAt(double NdotV, double perceptualRoughness);

} // namespace lookbench::test
