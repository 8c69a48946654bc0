#include "math/prefilter_samples.h"

#include "math/brdf.h"
#include "math/constants.h"
#include "math/sampling.h"

#include <algorithm>
#include <cmath>

namespace lookbench {

namespace {

// cos^2(theta_h) of the GGX half vector at CDF value u (sampling::importanceSampleGgx).
double cos2HalfAt(double u, double alpha)
{
    return std::max(0.0, (1.0 - u) / (1.0 + (alpha - 1.0) * (alpha + 1.0) * u));
}

struct Stratum {
    double weight;   // int NdotL du over the stratum (the part above the horizon)
    double cosLight; // NdotL whose weighted mean over the stratum it is
};

// Simpson in u over [u0, u1]: NdotL = 2 cos^2(theta_h) - 1 falls from 1 to 0 within u ~ alpha^2 of
// u = 1, so the last stratum needs the fine steps.
Stratum integrateStratum(double u0, double u1, double alpha)
{
    const int steps = 2048;
    const double h = (u1 - u0) / steps;
    double w = 0.0, wz = 0.0;
    for (int i = 0; i <= steps; ++i) {
        const double k = (i == 0 || i == steps) ? 1.0 : (i % 2 ? 4.0 : 2.0);
        const double z = std::max(0.0, 2.0 * cos2HalfAt(u0 + i * h, alpha) - 1.0);
        w += k * z;
        wz += k * z * z;
    }
    return {w * h / 3.0, w > 0.0 ? wz / w : 0.0};
}

} // namespace

std::vector<PrefilterSample> prefilterSamples(double roughness, unsigned count, int environmentSize, float maxLod,
                                              float lodBias)
{
    const double alpha = roughness * roughness;
    // Solid angle of one environment texel at mip 0 (the mean over the cube).
    const double omegaTexel = 4.0 * kPi / (6.0 * double(environmentSize) * environmentSize);
    // Strata of the GGX CDF in u, two samples each at azimuths phi and phi + pi. The weight of a
    // stratum is its exact integral of NdotL and its samples sit at its NdotL-weighted mean NdotL, so
    // any L(w) = a + b dot(d, w) prefilters to exactly a + b c(r) dot(d, R) whatever the count; the
    // pairs cancel the tangential part of b, which Hammersley's sets leave at up to 1% of b.
    // Only the part of the CDF above the horizon is stratified (NdotL = 0 at u = 1 / (1 + alpha^2)),
    // so a rough lobe keeps all its samples instead of losing half of them below the horizon.
    const unsigned pairs = count / 2, strata = pairs + (count % 2);
    const double uHorizon = 1.0 / (1.0 + alpha * alpha);
    std::vector<PrefilterSample> samples;
    samples.reserve(count);
    for (unsigned k = 0; k < strata; ++k) {
        const Stratum s = integrateStratum(uHorizon * k / strata, uHorizon * (k + 1) / strata, alpha);
        if (s.weight <= 0.0)
            continue;
        const double cos2 = 0.5 * (s.cosLight + 1.0);
        const double NdotH = std::sqrt(cos2), sinH = std::sqrt(std::max(0.0, 1.0 - cos2));
        // pdf over L = D NdotH / (4 VdotH) = D / 4 with V = N; alpha = 0 is a delta: read mip 0.
        double lod = 0.0;
        if (alpha > 0.0) {
            const double pdf = brdf::distributionGgx(NdotH, alpha) * 0.25;
            const double omegaSample = uHorizon / (double(count) * pdf);
            lod = 0.5 * std::log2(omegaSample / omegaTexel) + lodBias;
        }
        const float clampedLod = float(std::clamp(lod, 0.0, double(maxLod)));
        const double phi = kTwoPi * sampling::radicalInverse(k);
        const bool paired = k < pairs;
        for (int side = 0; side < (paired ? 2 : 1); ++side) {
            const double a = phi + side * kPi;
            const glm::dvec3 H(sinH * std::cos(a), sinH * std::sin(a), NdotH);
            const glm::dvec3 L = 2.0 * NdotH * H - glm::dvec3(0.0, 0.0, 1.0);
            samples.push_back({glm::vec3(L), clampedLod, float(s.weight)});
        }
    }
    return samples;
}

} // namespace lookbench
