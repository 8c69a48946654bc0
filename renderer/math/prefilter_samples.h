#pragma once
// The GGX sample set of one prefilter mip (N = V = R, so it is the same for every texel): directions
// in the tangent frame (+Z = R) with NdotL > 0, and the environment LOD each sample reads under
// filtered importance sampling (Colbert & Krivanek 2007, GPU Gems 3 ch. 20).

#include <glm/glm.hpp>

#include <vector>

namespace lookbench {

struct PrefilterSample {
    glm::vec3 direction; // L in the tangent frame, z = NdotL > 0
    float lod;           // environment mip to read: 0.5 log2(omega_s / omega_p) + 1, clamped to [0, maxLod]
    float weight;        // the sample's share of the NdotL-weighted lobe (the estimate divides by the sum)
};

// `count` samples of the GGX lobe for `roughness` above the horizon: strata of the GGX CDF, two
// samples each, opposite in azimuth.
// environmentSize is the face edge of the environment's mip 0; maxLod its last mip.
std::vector<PrefilterSample> prefilterSamples(double roughness, unsigned count, int environmentSize, float maxLod,
                                              float lodBias = 1.0f);

} // namespace lookbench
