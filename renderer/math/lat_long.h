#pragma once
// The lat-long mapping of CONVENTIONS.md. GLSL twin: shaders/common/lat_long.glsl (directionFromLatLong and
// latLongFromDirection, same names; u, v as one vec2 there).

#include <glm/glm.hpp>

namespace lookbench {

// u, v in [0, 1], v from the TOP of the image: phi = 2pi (u - 0.5), elevation = pi (0.5 - v).
glm::dvec3 directionFromLatLong(double u, double v);
// Inverse of directionFromLatLong; d need not be unit length. u in [0, 1), v in [0, 1].
glm::dvec2 latLongFromDirection(const glm::dvec3& d);
// Centre direction of pixel (x, y) of a W x H lat-long image.
glm::dvec3 latLongPixelDirection(int x, int y, int width, int height);
// Solid angle of pixel row y: (2pi / W) * (pi / H) * cos(elevation), exact for the band:
// (2pi / W) * (sin(top) - sin(bottom)).
double latLongPixelSolidAngle(int y, int width, int height);

} // namespace lookbench
