#include "math/sheen_dominant_direction.h"

#include "math/brdf_lut_reference.h"
#include "math/layered_brdf.h"

#include <algorithm>
#include <cmath>

namespace lookbench::brdf {

double sheenDominantSine(const glm::dvec3& centroid)
{
    const double length = glm::length(centroid);
    return length > 1e-12 ? std::clamp(centroid.x / length, -1.0, 1.0) : 0.0;
}

std::vector<float> computeSheenDominantTable(int size, int steps)
{
    std::vector<float> table(size_t(size) * size_t(size));
    forEachLutRowInParallel(size, [&](int y) {
        for (int x = 0; x < size; ++x) {
            const double NdotV = brdfLutNdotV(x, size);
            const glm::dvec3 m = integrateSheenCentroid(NdotV, brdfLutRoughness(y, size), steps);
            table[size_t(y) * size_t(size) + size_t(x)] = float(sheenDominantSine(m));
        }
    });
    return table;
}

} // namespace lookbench::brdf
