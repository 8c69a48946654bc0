#include "math/lat_long.h"

#include "math/constants.h"

#include <cmath>

namespace lookbench {

glm::dvec3 directionFromLatLong(double u, double v)
{
    const double phi = kTwoPi * (u - 0.5);
    const double elevation = kPi * (0.5 - v);
    return {std::cos(elevation) * std::cos(phi), std::sin(elevation), std::cos(elevation) * std::sin(phi)};
}

glm::dvec2 latLongFromDirection(const glm::dvec3& d)
{
    const glm::dvec3 n = glm::normalize(d);
    const double phi = std::atan2(n.z, n.x);
    const double elevation = std::asin(glm::clamp(n.y, -1.0, 1.0));
    double u = 0.5 + phi / kTwoPi;
    if (u >= 1.0)
        u -= 1.0;
    return {u, 0.5 - elevation / kPi};
}

glm::dvec3 latLongPixelDirection(int x, int y, int width, int height)
{
    return directionFromLatLong((x + 0.5) / width, (y + 0.5) / height);
}

double latLongPixelSolidAngle(int y, int width, int height)
{
    const double top = kPi * (0.5 - double(y) / height);
    const double bottom = kPi * (0.5 - double(y + 1) / height);
    return (kTwoPi / width) * (std::sin(top) - std::sin(bottom));
}

} // namespace lookbench
