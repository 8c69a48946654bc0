#include "ibl/accuracy_sweep.h"

#include "ibl/bake_validation.h"
#include "math/brdf_lut_reference.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace lookbench {
namespace {

// Worst error over the prefilter mips with roughness > 0 (mip 0 is a copy), total time of all mips.
SweepPoint prefilterPoint(const std::vector<PassReport>& reports, int samples, bool isDefault)
{
    SweepPoint p{"prefilter", "fis", samples};
    double sumSq = 0.0;
    int n = 0;
    for (const auto& r : reports)
        if (r.name.rfind("prefilter_", 0) == 0) {
            p.ms += r.gpuMs;
            if (r.roughness > 0.0) {
                p.maxAbsError = std::max(p.maxAbsError, r.maxAbsError);
                p.maxRelError = std::max(p.maxRelError, r.maxRelError);
                sumSq += r.rmsError * r.rmsError;
                ++n;
            }
        }
    p.rmsError = n ? std::sqrt(sumSq / n) : 0.0;
    p.isDefault = isDefault;
    return p;
}

} // namespace

std::vector<SweepPoint> sweepBakeAccuracy(IblBaker& baker, const HdrImage& image, const SweepOptions& options)
{
    std::vector<SweepPoint> points;
    auto done = [&](const SweepPoint& p) {
        points.push_back(p);
        if (options.progress)
            options.progress(p.pass + " " + p.method + " " + std::to_string(p.samples) + " samples: " +
                             std::to_string(p.ms) + " ms, max rel error " + std::to_string(100 * p.maxRelError) + "%");
    };
    const BakeSettings defaults;

    for (int samples : options.prefilterSamples) {
        BakeSettings s;
        s.prefilterSamples = samples;
        std::vector<PassReport> reports;
        const EnvironmentMaps maps = baker.bake(image, s, &reports);
        measureBakeErrors(image, maps, s, reports, options.referenceDirections);
        done(prefilterPoint(reports, samples, samples == defaults.prefilterSamples));
    }

    for (int source : options.irradianceSourceSizes)
        for (IrradianceMethod method : {IrradianceMethod::SphericalHarmonics, IrradianceMethod::CosineConvolution}) {
            BakeSettings s;
            s.irradianceMethod = method;
            s.irradianceSourceSize = source;
            s.prefilterLevels = 1; // the prefilter is not what this point measures
            std::vector<PassReport> reports;
            const EnvironmentMaps maps = baker.bake(image, s, &reports);
            measureBakeErrors(image, maps, s, reports, options.referenceDirections);
            for (const auto& r : reports)
                if (r.name == "irradiance") {
                    SweepPoint p{"irradiance", method == IrradianceMethod::SphericalHarmonics ? "sh9" : "convolution",
                                 r.samples, r.gpuMs, r.maxAbsError, r.rmsError, r.maxRelError};
                    p.isDefault = method == defaults.irradianceMethod && source == defaults.irradianceSourceSize;
                    done(p);
                }
        }

    // The LUT: GPU pass with each estimator against the 2^18-sample half-vector reference.
    const int size = kBrdfLutSize;
    std::vector<std::pair<int, int>> texels;
    for (int y = 0; y < size; y += 9)
        for (int x : {0, 1, 2, 4, 8, 32, 64, 127})
            texels.emplace_back(x, y);
    std::vector<glm::dvec2> reference;
    for (const auto& [x, y] : texels)
        reference.push_back(integrateBrdfLut(brdfLutNdotV(x, size), brdfLutRoughness(y, size), 1u << 18,
                                             BrdfLutSampling::HalfVectors));
    for (int samples : options.lutSamples)
        for (BrdfLutSampling sampling : {BrdfLutSampling::VisibleNormals, BrdfLutSampling::HalfVectors}) {
            SweepPoint p{"brdf_lut", sampling == BrdfLutSampling::VisibleNormals ? "visible-normals" : "half-vectors",
                         samples};
            std::vector<float> table;
            if (sampling == BrdfLutSampling::VisibleNormals) {
                table = baker.computeBrdfLutOnGpu(size, unsigned(samples), &p.ms);
            } else {
                // The GPU pass implements the default estimator only; time the CPU twin instead.
                const auto start = std::chrono::steady_clock::now();
                table = computeBrdfLut(size, unsigned(samples), sampling);
                p.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
                p.method += " (cpu)";
            }
            double sumSq = 0.0;
            for (size_t i = 0; i < texels.size(); ++i) {
                const auto [x, y] = texels[i];
                for (int c = 0; c < 2; ++c) {
                    const double e = std::abs(table[(size_t(y) * size + x) * 2 + c] - reference[i][c]);
                    p.maxAbsError = std::max(p.maxAbsError, e);
                    sumSq += e * e;
                }
            }
            p.rmsError = std::sqrt(sumSq / (2.0 * texels.size()));
            p.maxRelError = p.maxAbsError;
            p.isDefault = sampling == BrdfLutSampling::VisibleNormals && unsigned(samples) == kBrdfLutSamples;
            done(p);
        }
    return points;
}

} // namespace lookbench
