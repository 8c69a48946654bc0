#pragma once
// Synthetic sun-and-sky environments with a known sun (issue 22, docs/hdri-sun.md), for the tests and
// `lookbench bench`'s hdriSun section: a smooth sky
// (brighter toward the zenith, a dim ground) plus a uniform disc of given direction, angular radius and
// irradiance. Texels near the disc are supersampled 16 x 16 (solid-angle weighted), so the image holds
// the disc's exact irradiance up to the rim's sampling (under 0.1 % at 0.5 degrees, 1024 x 512).

#include "image/hdr_image.h"

#include <glm/glm.hpp>

namespace lookbench {

struct SunSky {
    glm::vec3 sunDirection{0.0f, 0.5f, 0.866025f}; // toward the sun, environment frame (normalised)
    float sunRadiusDegrees = 0.5f;
    glm::vec3 sunIrradiance{30.0f, 27.0f, 22.0f};  // the disc's radiance times its solid angle
    glm::vec3 zenith{0.25f, 0.45f, 1.0f};          // sky radiance straight up
    glm::vec3 horizon{0.9f, 0.9f, 1.0f};
    glm::vec3 ground{0.2f, 0.18f, 0.15f};
};

HdrImage makeSunSky(const SunSky& sky, int width = 1024, int height = 512);
// The sky of `sky` alone, without its sun (what a split should leave, up to the disc's fill).
glm::vec3 sunSkyBackground(const SunSky& sky, const glm::vec3& direction);

} // namespace lookbench
