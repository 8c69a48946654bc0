#include "math/brdf_lut_reference.h"

#include "math/brdf.h"
#include "math/sampling.h"

#include <algorithm>
#include <cmath>
#include <thread>

namespace lookbench {

double smithG1Ggx(double NdotV, double alpha)
{
    const double a2 = alpha * alpha;
    return 2.0 * NdotV / (NdotV + std::sqrt(a2 + (1.0 - a2) * NdotV * NdotV));
}

glm::dvec3 sampleGgxVisibleNormal(const glm::dvec3& V, double alpha, const glm::dvec2& xi)
{
    // Stretch the view to the hemisphere configuration, sample the projected disk, unstretch.
    const glm::dvec3 Vh = glm::normalize(glm::dvec3(alpha * V.x, alpha * V.y, V.z));
    const double lensq = Vh.x * Vh.x + Vh.y * Vh.y;
    const glm::dvec3 T1 = lensq > 0.0 ? glm::dvec3(-Vh.y, Vh.x, 0.0) / std::sqrt(lensq) : glm::dvec3(1.0, 0.0, 0.0);
    const glm::dvec3 T2 = glm::cross(Vh, T1);
    const double r = std::sqrt(xi.x);
    const double phi = kTwoPi * xi.y;
    const double t1 = r * std::cos(phi);
    const double s = 0.5 * (1.0 + Vh.z);
    const double t2 = (1.0 - s) * std::sqrt(std::max(0.0, 1.0 - t1 * t1)) + s * r * std::sin(phi);
    const glm::dvec3 Nh = t1 * T1 + t2 * T2 + std::sqrt(std::max(0.0, 1.0 - t1 * t1 - t2 * t2)) * Vh;
    return glm::normalize(glm::dvec3(alpha * Nh.x, alpha * Nh.y, std::max(0.0, Nh.z)));
}

glm::dvec2 integrateBrdfLut(double NdotV, double roughness, unsigned samples, BrdfLutSampling sampling)
{
    NdotV = std::max(NdotV, 1e-4);
    const glm::dvec3 V(std::sqrt(1.0 - NdotV * NdotV), 0.0, NdotV);
    const double alpha = roughness * roughness;
    const double k = brdf::smithKIbl(roughness);
    const double g1v = smithG1Ggx(NdotV, alpha);
    double A = 0.0, B = 0.0;
    for (unsigned i = 0; i < samples; ++i) {
        const glm::dvec2 xi = sampling::hammersley(i, samples);
        const glm::dvec3 H = sampling == BrdfLutSampling::VisibleNormals
                                 ? sampleGgxVisibleNormal(V, alpha, xi)
                                 : sampling::importanceSampleGgx(xi, alpha);
        const double VdotH = glm::dot(V, H);
        const glm::dvec3 L = 2.0 * VdotH * H - V;
        const double NdotL = L.z;
        const double NdotH = H.z;
        if (NdotL <= 0.0 || VdotH <= 0.0 || NdotH <= 0.0)
            continue;
        const double G = brdf::geometrySmith(NdotV, NdotL, k);
        // f cos / pdf: pdf_L = G1(V) D / (4 NdotV) for visible normals, D NdotH / (4 VdotH) for half vectors.
        const double weight = sampling == BrdfLutSampling::VisibleNormals ? G / g1v : G * VdotH / (NdotH * NdotV);
        const double Fc = std::pow(1.0 - VdotH, 5.0);
        A += (1.0 - Fc) * weight;
        B += Fc * weight;
    }
    return {A / samples, B / samples};
}

void forEachLutRowInParallel(int size, const std::function<void(int row)>& row)
{
    const unsigned threads = std::max(1u, std::thread::hardware_concurrency());
    std::vector<std::thread> pool;
    for (unsigned t = 0; t < threads; ++t)
        pool.emplace_back([&, t] {
            for (int y = int(t); y < size; y += int(threads))
                row(y);
        });
    for (auto& th : pool)
        th.join();
}

std::vector<float> computeBrdfLut(int size, unsigned samples, BrdfLutSampling sampling)
{
    std::vector<float> table(size_t(size) * size * 2);
    forEachLutRowInParallel(size, [&](int y) {
        for (int x = 0; x < size; ++x) {
            const glm::dvec2 ab = integrateBrdfLut(brdfLutNdotV(x, size), brdfLutRoughness(y, size), samples, sampling);
            table[(size_t(y) * size + x) * 2] = float(ab.x);
            table[(size_t(y) * size + x) * 2 + 1] = float(ab.y);
        }
    });
    return table;
}

} // namespace lookbench
