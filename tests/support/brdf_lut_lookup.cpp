#include "support/brdf_lut_lookup.h"

#include "ibl/brdf_lut.h"

#include <algorithm>
#include <cmath>

namespace lookbench::test {

namespace {

// Bilinear over a size x size table of pairs in the LUT's layout.
glm::dvec2 pairTableAt(const std::vector<float>& t, int size, double NdotV, double perceptualRoughness)
{
    const auto axis = [size](double v, int* i0, int* i1) {
        const double p = std::clamp(v * size - 0.5, 0.0, double(size - 1));
        *i0 = int(std::floor(p));
        *i1 = std::min(*i0 + 1, size - 1);
        return p - *i0;
    };
    int x0, x1, y0, y1;
    const double fx = axis(NdotV, &x0, &x1), fy = axis(perceptualRoughness, &y0, &y1);
    const auto at = [&](int x, int y) {
        const size_t i = (size_t(y) * size_t(size) + size_t(x)) * 2;
        return glm::dvec2(t[i], t[i + 1]);
    };
    return (at(x0, y0) * (1 - fx) + at(x1, y0) * fx) * (1 - fy) + (at(x0, y1) * (1 - fx) + at(x1, y1) * fx) * fy;
}

} // namespace

glm::dvec2 brdfLutAt(double NdotV, double perceptualRoughness)
{
    int size = 0;
    const std::vector<float>& t = BrdfLut::table(&size);
    return pairTableAt(t, size, NdotV, perceptualRoughness);
}

glm::dvec2 dominantMixAt(double NdotV, double perceptualRoughness)
{
    int size = 0;
    BrdfLut::table(&size);
    return pairTableAt(BrdfLut::dominantMixTable(), size, NdotV, perceptualRoughness);
}

} // namespace lookbench::test
