#include "math/sun_split.h"

#include "math/lat_long.h"

#include <algorithm>
#include <cmath>

namespace lookbench {

HdrImage removeSun(const HdrImage& image, const SunDetection& detection)
{
    HdrImage out = image;
    if (!detection.sun.present || detection.width != image.width || detection.height != image.height)
        return out;
    for (std::uint32_t i : detection.texels) {
        if (i >= out.pixels.size())
            continue;
        glm::vec3& c = out.pixels[i];
        for (int k = 0; k < 3; ++k) {
            const float v = std::isfinite(c[k]) && c[k] > 0.0f ? std::min(c[k], kMaxHdriRadiance) : 0.0f;
            c[k] = std::min(v, detection.fill[k]);
        }
    }
    return out;
}

glm::dvec3 removedIrradiance(const HdrImage& image, const HdrImage& removed)
{
    glm::dvec3 sum(0.0);
    if (image.width != removed.width || image.height != removed.height)
        return sum;
    for (int y = 0; y < image.height; ++y) {
        const double dw = latLongPixelSolidAngle(y, image.width, image.height);
        for (int x = 0; x < image.width; ++x) {
            const glm::vec3 a = image.at(x, y), b = removed.at(x, y);
            for (int k = 0; k < 3; ++k)
                if (std::isfinite(a[k]) && std::isfinite(b[k]))
                    sum[k] += (double(std::max(a[k], 0.0f)) - double(b[k])) * dw;
        }
    }
    return sum;
}

} // namespace lookbench
