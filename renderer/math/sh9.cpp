#include "math/sh9.h"

namespace lookbench {

std::array<double, 9> sh9Basis(const glm::dvec3& d)
{
    return {0.282094791773878,
            0.488602511902920 * d.y,
            0.488602511902920 * d.z,
            0.488602511902920 * d.x,
            1.092548430592079 * d.x * d.y,
            1.092548430592079 * d.y * d.z,
            0.315391565252520 * (3.0 * d.z * d.z - 1.0),
            1.092548430592079 * d.x * d.z,
            0.546274215296040 * (d.x * d.x - d.y * d.y)};
}

Sh9 sh9RadianceToIrradianceOverPi(const Sh9& radiance)
{
    // A_l / pi: 1, 2/3, 1/4.
    constexpr double band[9] = {1.0, 2.0 / 3.0, 2.0 / 3.0, 2.0 / 3.0, 0.25, 0.25, 0.25, 0.25, 0.25};
    Sh9 out;
    for (int i = 0; i < 9; ++i)
        out[i] = radiance[i] * band[i];
    return out;
}

glm::dvec3 sh9Evaluate(const Sh9& c, const glm::dvec3& d)
{
    const auto y = sh9Basis(d);
    glm::dvec3 sum(0.0);
    for (int i = 0; i < 9; ++i)
        sum += c[i] * y[i];
    return sum;
}

} // namespace lookbench
