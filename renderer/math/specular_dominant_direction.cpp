#include "math/specular_dominant_direction.h"

#include "math/brdf.h"
#include "math/brdf_lut_reference.h"
#include "math/sampling.h"

#include <algorithm>
#include <cmath>

namespace lookbench {

SpecularLobeMoments integrateSpecularLobeMoments(double NdotV, double roughness, unsigned samples)
{
    NdotV = std::clamp(NdotV, 1e-4, 1.0);
    const glm::dvec3 V(std::sqrt(1.0 - NdotV * NdotV), 0.0, NdotV);
    const double alpha = roughness * roughness;
    const double k = brdf::smithKIbl(roughness);
    const double g1v = smithG1Ggx(NdotV, alpha);
    SpecularLobeMoments sum;
    for (unsigned i = 0; i < samples; ++i) {
        const glm::dvec3 H = sampleGgxVisibleNormal(V, alpha, sampling::hammersley(i, samples));
        const double VdotH = glm::dot(V, H);
        const glm::dvec3 L = 2.0 * VdotH * H - V;
        if (L.z <= 0.0 || VdotH <= 0.0 || H.z <= 0.0)
            continue;
        const double weight = brdf::geometrySmith(NdotV, L.z, k) / g1v; // f cos / pdf, as the LUT's
        const double Fc = std::pow(1.0 - VdotH, 5.0);
        sum.a += L * ((1.0 - Fc) * weight);
        sum.b += L * (Fc * weight);
    }
    sum.a /= double(samples);
    sum.b /= double(samples);
    return sum;
}

double dominantMixToward(const glm::dvec3& centroid, double NdotV)
{
    NdotV = std::clamp(NdotV, 1e-4, 1.0);
    // R = (-sin, 0, cos); (1 - t) R + t N is parallel to the centroid M where
    // (1 - t)(Rx Mz - Rz Mx) - t Mx = 0.
    const double Rx = -std::sqrt(1.0 - NdotV * NdotV), Rz = NdotV;
    const double along = Rx * centroid.z - Rz * centroid.x;
    const double denominator = along + centroid.x;
    if (std::abs(denominator) < 1e-12) // R = N (normal incidence) or no lobe: every t gives R
        return 0.0;
    return std::clamp(along / denominator, -2.0, 1.0);
}

std::vector<float> computeSpecularDominantTable(int size, unsigned samples)
{
    std::vector<float> table(size_t(size) * size * 2);
    forEachLutRowInParallel(size, [&](int y) {
        for (int x = 0; x < size; ++x) {
            const double NdotV = brdfLutNdotV(x, size);
            const SpecularLobeMoments m = integrateSpecularLobeMoments(NdotV, brdfLutRoughness(y, size), samples);
            table[(size_t(y) * size + x) * 2] = float(dominantMixToward(m.a, NdotV));
            table[(size_t(y) * size + x) * 2 + 1] = float(dominantMixToward(m.b, NdotV));
        }
    });
    return table;
}

} // namespace lookbench
