#pragma once
// CPU references of the IBL bake passes, computed straight from the lat-long source (not from the GPU's
// intermediate cube), so they measure the whole chain's error. Slow on purpose: they integrate by
// brute force over source pixels and are evaluated at a few dozen directions per pass.

#include "image/hdr_image.h"
#include "math/sh9.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace lookbench {

// Bilinear sample of the lat-long image at direction d: u wraps, v clamps (as the GPU's sampler).
glm::dvec3 sampleLatLongBilinear(const HdrImage& image, const glm::dvec3& d);

// Box-downsamples a lat-long image by 2 (odd sizes keep their last row/column), weighting each
// pixel by its solid angle so the integral over the sphere is preserved.
HdrImage downsampleLatLong(const HdrImage& image);

// A lat-long mip pyramid, level 0 = the image itself, down to 8 pixels wide.
std::vector<HdrImage> latLongPyramid(const HdrImage& image);

// E(n) / pi by direct integration of L max(0, n.w) over every pixel of `image`.
glm::dvec3 irradianceReference(const HdrImage& image, const glm::dvec3& n);

// SH9 projection of the radiance of `image` (solid-angle weighted).
Sh9 projectLatLongSh9(const HdrImage& image);

// The prefiltered radiance for roughness r at direction R with N = V = R, NdotL-weighted over the GGX
// lobe (Karis 2013): sum L D(h) NdotL dw / sum D(h) NdotL dw, integrated over the pyramid level whose
// pixels are small against the lobe and restricted to where D is above 1e-4 of its peak.
// Roughness 0 returns the bilinear sample at R.
glm::dvec3 prefilterReference(const std::vector<HdrImage>& pyramid, const glm::dvec3& R, double roughness);

// c(r): the NdotL-weighted mean of dot(l, R) over the GGX lobe, so a linear environment
// L(w) = a + b dot(d, w) prefilters to a + b c(r) dot(d, R) (CONVENTIONS.md).
double prefilterLinearFactor(double roughness);

// The prefilter mip the real-time lookup reads for perceptual roughness r out of `levels` mips: mip m
// holds m / (levels - 1), and between two mips the blend is linear in r^4 (alpha^2), so a glossy
// lobe reads mostly the sharper one. C++ twin of iblPrefiltered() in shaders/pbr/ibl.glsl.
inline double prefilterLod(double roughness, int levels)
{
    const double top = double(std::max(levels - 1, 0));
    const double x = roughness * top, m = std::min(std::floor(x), std::max(top - 1.0, 0.0));
    const double x4 = x * x * x * x, m4 = m * m * m * m, n4 = (m + 1.0) * (m + 1.0) * (m + 1.0) * (m + 1.0);
    return m + (x4 - m4) / (n4 - m4);
}

// Directions spread over the sphere (spherical Fibonacci), for sampling errors evenly.
std::vector<glm::dvec3> fibonacciDirections(int count);

} // namespace lookbench
