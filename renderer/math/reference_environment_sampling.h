#pragma once
// Importance sampling of the environment for the reference mode's estimator: a discrete
// distribution over the texels of a small cube level (at most kEnvironmentSamplingFace^2 per face),
// proportional to luminance x solid angle plus a floor (so every direction keeps a nonzero density
// and the estimator stays unbiased where the coarse level under-represents the base level). Within
// a texel, face coordinates are uniform, so the density over directions is
//   pdf(w) = areaDensity(texel) / |major axis component of w|^3
// (dw = dA / (1 + a^2 + b^2)^(3/2) on the unit-distance face plane, = dA |m|^3 for unit w).
// shaders/reference/environment_estimator.glsl samples and evaluates it. Plain C++, no GL.

#include <vector>

namespace lookbench::reference {

constexpr int kEnvironmentSamplingFace = 64;
// Share of the distribution spread uniformly over the sphere, against a 0 density where a bright
// texel of the base level averaged to near-black in the coarse level.
constexpr double kEnvironmentUniformShare = 0.05;

struct EnvironmentDistribution {
    int faceSize = 0;            // N: texel index i -> face i / N^2, row (i / N) % N, column i % N
    std::vector<float> cdf;      // inclusive CDF over the 6 N^2 texels, last entry 1
    std::vector<float> areaDensity; // per texel: P(texel) / texel area in face coordinates [-1, 1]^2
};

// `rgba`: 6 faces of faceSize^2 RGBA floats in GL cube order and upload row order (glGetTextureImage).
EnvironmentDistribution buildEnvironmentDistribution(const std::vector<float>& rgba, int faceSize);

} // namespace lookbench::reference
