#pragma once
// The sun of a lat-long HDRI (issue 22): the dominant compact light of an environment, found so it can
// be split off as a directional light of angular size (math/sun_split.h) and the remaining sky baked
// with less error (docs/hdri-sun.md). Plain C++, no GL: the editor runs it on the loader thread, the
// baker before its passes, the tests on synthetic skies.
//
// Method: texels brighter than a threshold between the sky's median and the peak luminance form
// regions (8-connected, wrapping across the lat-long seam, and across each pole to the texel half a
// turn away); the region of most power is the candidate. Its sky level (the fill) is the mean of a
// ring of texels around it; what is above the fill is the sun. Direction: the solid-angle and
// luminance weighted centroid of that excess (3D vectors, so the seam and the poles need no care);
// angular radius: from the excess' second moment about the centroid (a uniform disc of radius r has
// a mean squared angle of r^2 / 2), less the texels' own footprint; colour: the excess integrated as
// irradiance at normal incidence.

#include "image/hdr_image.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace lookbench {

// A directional light of angular size, in the environment's own frame (the lat-long mapping of
// CONVENTIONS.md, before the scene's environment rotation).
struct SunLight {
    bool present = false;
    glm::vec3 direction{0.0f, 1.0f, 0.0f}; // unit, toward the sun
    float angularRadius = 0.0f;            // radians, of the disc
    glm::vec3 irradiance{0.0f};            // W/m^2-like: the disc's radiance integrated over its solid angle
    // Mean radiance over the disc: irradiance / (2 pi (1 - cos r)).
    glm::vec3 discRadiance() const;
    bool operator==(const SunLight&) const = default;
};

struct SunDetectionSettings {
    // A sun must carry at least this share of the environment's power (luminance times solid angle):
    // a clear sky's sun carries 60-90 %; the low sun of the shipped sunset.exr only 2.4 % (the sky near
    // the horizon is most of its light), yet it is 7000 times the median texel and makes the highlight.
    double minPowerShare = 0.01;
    // and at least this many times the power of the next brightest region: one light dominates
    // (a studio's equal softboxes do not).
    double minDominance = 2.0;
    // and its peak must be at least this many times the median texel: a sun is 1e3 to 1e7 times its sky.
    double minPeakOverMedian = 100.0;
    // and it must be compact: a disc of larger radius is an overcast bright patch, not a sun.
    double maxAngularRadiusDegrees = 8.0;
};

struct SunDetection {
    SunLight sun;                 // present only when found
    std::string reason;           // why there is no sun ("" when found)
    double powerShare = 0.0;      // the candidate's excess power over the environment's total
    double dominance = 0.0;       // the candidate region's power over the next brightest region's
    double peakOverMedian = 0.0;  // peak luminance over the median texel's
    double angularRadiusDegrees = 0.0;
    // The candidate region (indices y * width + x) and the sky level that replaces it in a split.
    std::vector<std::uint32_t> texels;
    glm::vec3 fill{0.0f};
    int width = 0, height = 0;    // of the image the texels index
};

// Rec. 709 luminance, the weights the rest of the renderer uses.
double sunLuminance(const glm::vec3& rgb);

// Finds the sun of `image` (sanitised as loadHdri leaves it; NaN, Inf and negative texels still
// count as 0 here). Never throws; 0 x 0 and 1 x 1 images have no sun.
SunDetection detectSun(const HdrImage& image, const SunDetectionSettings& settings = {});

// "sun 31.2 deg up, azimuth 104.0 deg, radius 0.53 deg, irradiance 4.1e+02 (share 72 %)" or
// "no sun found: <reason>", for the editor and the command line.
std::string describeSun(const SunDetection& detection);

} // namespace lookbench
