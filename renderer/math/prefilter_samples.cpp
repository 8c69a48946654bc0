#include "math/prefilter_samples.h"

#include "math/brdf.h"
#include "math/constants.h"
#include "math/sampling.h"

#include <algorithm>
#include <cmath>

namespace lookbench {

std::vector<PrefilterSample> prefilterSamples(double roughness, unsigned count, int environmentSize, float maxLod,
                                              float lodBias)
{
    const double alpha = roughness * roughness;
    // Solid angle of one environment texel at mip 0 (the mean over the cube).
    const double omegaTexel = 4.0 * kPi / (6.0 * double(environmentSize) * environmentSize);
    std::vector<PrefilterSample> samples;
    samples.reserve(count);
    for (unsigned i = 0; i < count; ++i) {
        const glm::dvec3 H = sampling::importanceSampleGgx(sampling::hammersley(i, count), alpha);
        const double NdotH = H.z;
        const glm::dvec3 L = 2.0 * NdotH * H - glm::dvec3(0.0, 0.0, 1.0);
        if (L.z <= 0.0)
            continue;
        // pdf over L = D NdotH / (4 VdotH) = D / 4 with V = N; alpha = 0 is a delta: read mip 0.
        double lod = 0.0;
        if (alpha > 0.0) {
            const double pdf = brdf::distributionGgx(NdotH, alpha) * 0.25;
            const double omegaSample = 1.0 / (double(count) * pdf);
            lod = 0.5 * std::log2(omegaSample / omegaTexel) + lodBias;
        }
        samples.push_back({glm::vec3(L), float(std::clamp(lod, 0.0, double(maxLod)))});
    }
    return samples;
}

} // namespace lookbench
