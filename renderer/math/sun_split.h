#pragma once
// Splitting the sun off an environment (issue 22): the texels of a detected sun (math/sun_detection.h)
// are replaced by the sky level around them (never raised: a texel keeps min(texel, fill) per
// channel), so the energy taken out of the image is exactly the SunLight's irradiance, which the
// renderer adds back as a directional light of that angular size. The environment then bakes
// without its sharpest feature: the SH9 irradiance and the 64-sample prefilter are far closer.

#include "image/hdr_image.h"
#include "math/sun_detection.h"

namespace lookbench {

// `image` without its sun; `image` itself when the detection found none (or indexes another size).
// NaN, Inf and negative texels inside the sun become the fill like the rest.
HdrImage removeSun(const HdrImage& image, const SunDetection& detection);

// The irradiance (at normal incidence to the sun, per channel) that removeSun takes out of `image`:
// equal to detection.sun.irradiance; the tests check the two against each other.
glm::dvec3 removedIrradiance(const HdrImage& image, const HdrImage& removed);

} // namespace lookbench
