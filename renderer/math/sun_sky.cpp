#include "math/sun_sky.h"

#include "math/constants.h"
#include "math/lat_long.h"

#include <algorithm>
#include <cmath>

namespace lookbench {

glm::vec3 sunSkyBackground(const SunSky& sky, const glm::vec3& direction)
{
    const float up = direction.y;
    if (up < 0.0f)
        return sky.ground;
    return glm::mix(sky.horizon, sky.zenith, std::sqrt(up));
}

HdrImage makeSunSky(const SunSky& sky, int width, int height)
{
    const glm::dvec3 sun = glm::normalize(glm::dvec3(sky.sunDirection));
    const double radius = sky.sunRadiusDegrees * kPi / 180.0;
    const double cosRadius = std::cos(radius);
    const glm::dvec3 discRadiance = glm::dvec3(sky.sunIrradiance) / (kTwoPi * (1.0 - cosRadius));
    // Texels whose centre is within the disc plus two texel diagonals are supersampled.
    const double texel = kPi / height * 2.0 * std::sqrt(2.0);
    const double nearSun = std::cos(std::min(radius + 2.0 * texel, kPi));
    constexpr int kSub = 16;
    return makeHdrImage(width, height, [&](int x, int y) {
        const glm::dvec3 centre = latLongPixelDirection(x, y, width, height);
        const bool poleRow = y == 0 || y == height - 1; // texels narrow to a point: sample them too
        if (glm::dot(centre, sun) < nearSun && !(poleRow && sun.y * sun.y > 0.9))
            return glm::vec3(sunSkyBackground(sky, glm::vec3(centre)));
        glm::dvec3 sum(0.0);
        double weight = 0.0;
        for (int j = 0; j < kSub; ++j)
            for (int i = 0; i < kSub; ++i) {
                const double u = (x + (i + 0.5) / kSub) / width, v = (y + (j + 0.5) / kSub) / height;
                const glm::dvec3 d = directionFromLatLong(u, v);
                const double dw = std::cos(kPi * (0.5 - v)); // solid angle of the sub-texel
                glm::dvec3 value = glm::dvec3(sunSkyBackground(sky, glm::vec3(d)));
                if (glm::dot(d, sun) >= cosRadius)
                    value += discRadiance;
                sum += value * dw;
                weight += dw;
            }
        return glm::vec3(sum / std::max(weight, 1e-300));
    });
}

} // namespace lookbench
