#include "math/reference_environment_sampling.h"

#include "math/constants.h"
#include "math/cube_map.h"

#include <algorithm>

namespace lookbench::reference {

EnvironmentDistribution buildEnvironmentDistribution(const std::vector<float>& rgba, int faceSize)
{
    EnvironmentDistribution d;
    d.faceSize = faceSize;
    const size_t n = size_t(faceSize) * size_t(faceSize);
    if (faceSize <= 0 || rgba.size() < 6 * n * 4)
        return d;
    std::vector<double> weight(6 * n);
    double luminanceTotal = 0.0;
    for (size_t i = 0; i < 6 * n; ++i) {
        const int x = int(i % size_t(faceSize)), y = int((i / size_t(faceSize)) % size_t(faceSize));
        const float* t = &rgba[i * 4];
        // Non-finite or negative texels (a bake that overflowed) get no extra weight, only the floor.
        double lum = 0.2126 * t[0] + 0.7152 * t[1] + 0.0722 * t[2];
        if (!(lum > 0.0) || !(lum < 1e30))
            lum = 0.0;
        weight[i] = lum * cubeTexelSolidAngle(x, y, faceSize);
        luminanceTotal += weight[i];
    }
    // The uniform share: kEnvironmentUniformShare of the total, spread by solid angle.
    const double floorPerSteradian =
        luminanceTotal > 0.0 ? luminanceTotal * kEnvironmentUniformShare / (1.0 - kEnvironmentUniformShare) / (4.0 * kPi)
                             : 1.0;
    double total = 0.0;
    for (size_t i = 0; i < 6 * n; ++i) {
        const int x = int(i % size_t(faceSize)), y = int((i / size_t(faceSize)) % size_t(faceSize));
        weight[i] += floorPerSteradian * cubeTexelSolidAngle(x, y, faceSize);
        total += weight[i];
    }
    d.cdf.resize(6 * n);
    d.areaDensity.resize(6 * n);
    const double texelArea = 4.0 / double(n); // (2 / N)^2
    double running = 0.0;
    for (size_t i = 0; i < 6 * n; ++i) {
        running += weight[i] / total;
        d.cdf[i] = float(running);
    }
    d.cdf.back() = 1.0f;
    // The probability a texel is actually drawn with is the step of the float CDF the shader
    // searches, not the double it was rounded from (near 1 a float step is 6e-8: a small texel's
    // share could be off by several percent, and MIS weights with a wrong pdf are biased).
    for (size_t i = 0; i < 6 * n; ++i) {
        const double step = double(d.cdf[i]) - (i ? double(d.cdf[i - 1]) : 0.0);
        d.areaDensity[i] = float(step / texelArea);
    }
    return d;
}

} // namespace lookbench::reference
