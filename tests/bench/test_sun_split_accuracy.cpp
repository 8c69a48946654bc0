// Issue 22's sun split judged in the shaded image (bench/sun_split_accuracy.h, docs/hdri-sun.md): the
// real-time preview sphere against the reference mode, RMS of the relative luminance difference over
// the sphere's pixels, dielectric and metal at roughness 0.1 / 0.5 / 0.9, on sunset.exr and two
// synthetic sun-and-sky environments (0.5 and 3 degree suns), with and without the split. Every
// figure is printed first; the bounds are the measured values rounded up (docs/hdri-sun.md has the
// table). The reference's own noise (1024 samples, two independent halves) is measured and taken
// out in quadrature for the bounds.
#include "bench/sun_split_accuracy.h"
#include "math/sun_detection.h"
#include "support/headless_renderer.h"
#include "support/test_support.h"

#include <QCoreApplication>
#include <QTest>

#include <map>

using namespace lookbench;
using namespace lookbench::bench;

namespace {
// Measured (llvmpipe, 48 x 48, docs/hdri-sun.md): reference noise 0.5-3.2 %. Split, without the
// reference's noise: synthetic suns 1.4-3.5 % for the dielectric, 1.8-4.7 % for the metal (worst at
// roughness 0.1 under the 3 degree sun: its highlight); unsplit 29-188 %. sunset.exr: 1.1-3.5 %
// dielectric, 6.2-9.0 % metal, off in the remaining environment (its sun's part 1.3-2.6 %, the two
// references' noise included). Before the lookup blended mips by alpha^2 and faced the dominant
// direction (docs/ibl.md) the metals were 2.5-7.3 % and 8-28 %.
constexpr double kNoiseBound = 0.04;
constexpr double kSyntheticDielectricBound = 0.04;
constexpr double kSyntheticMetalBound = 0.052;
constexpr double kSunsetDielectricBound = 0.04;
constexpr double kSunsetMetalBound = 0.10;
// With the sampled specular lobe (RenderOptions::sampledSpecular, docs/ibl.md): sunset.exr's metals
// 2.2-3.6 %, the synthetic skies' 0.8-3.5 %; the dielectrics as the split sum's (their specular is small).
constexpr double kSampledBound = 0.04;
} // namespace

class SunSplitAccuracyTest : public QObject {
    Q_OBJECT
    std::unique_ptr<HeadlessContext> m_context;
    std::vector<SunSplitEnvironment> m_environments;

    void measure(size_t index)
    {
        ShaderLibrary shaders;
        SunSplitSettings settings;
        settings.size = 48; // about 1300 sphere pixels: the llvmpipe reference in minutes, not tens
        settings.breakdown = true;
        const SunSplitReport report = measureSunSplit(shaders, {m_environments[index]}, settings);
        for (const SunSplitEnvironmentReport& e : report.environments)
            qInfo("%s: %s; bake %.1f ms unsplit, %.1f ms split", e.name.c_str(), e.sun.c_str(), e.bakeMsUnsplit,
                  e.bakeMsSplit);
        for (const SunSplitRow& r : report.rows)
            qInfo("%-24s %-10s roughness %.1f: unsplit %6.2f %%, split %6.2f %% (reference noise %.2f %%; without it "
                  "%.2f %% and %.2f %%, sampled specular %.2f %%; %d pixels)",
                  r.environment.c_str(), r.material.c_str(), double(r.roughness), 100.0 * r.unsplit, 100.0 * r.split,
                  100.0 * r.referenceNoise, 100.0 * r.unsplitDenoised(), 100.0 * r.splitDenoised(),
                  100.0 * r.splitSampledDenoised(), r.pixels);
        for (const SunSplitRow& r : report.rows)
            qInfo(
                "%-24s %-10s roughness %.1f: the split's error from its remaining environment %.2f %% (noise %.2f %%), "
                "from its sun %.2f %%; rim %.2f %% (%d pixels), centre %.2f %% (%d pixels)",
                r.environment.c_str(), r.material.c_str(), double(r.roughness), 100.0 * r.breakdown.remaining,
                100.0 * r.breakdown.remainingNoise, 100.0 * r.breakdown.sun, 100.0 * r.breakdown.rim,
                r.breakdown.rimPixels, 100.0 * r.breakdown.centre, r.breakdown.centrePixels);
        for (const SunSplitEnvironmentReport& e : report.environments)
            QVERIFY2(e.found, e.name.c_str());
        for (const SunSplitRow& r : report.rows) {
            const QByteArray what = QByteArray(r.environment.c_str()) + " " + r.material.c_str() + " " +
                                    QByteArray::number(double(r.roughness));
            QVERIFY2(r.pixels > 800, what);
            QVERIFY2(std::isfinite(r.split) && std::isfinite(r.unsplit), what);
            // The reference must be good enough to judge a few percent.
            QVERIFY2(r.referenceNoise < kNoiseBound, what);
            const bool sunset = r.environment == "sunset.exr", metal = r.material == "metal";
            const double bound = sunset ? (metal ? kSunsetMetalBound : kSunsetDielectricBound)
                                        : (metal ? kSyntheticMetalBound : kSyntheticDielectricBound);
            QVERIFY2(r.splitDenoised() < bound, what);
            // The sampled lobe is never worse than the split sum's lookup (within the reference's noise),
            // and on sunset.exr's metals, where the lookup's N = V = R lobe and its irradiance-shaped
            // multiple scattering were 6-9 % off, it takes most of the error away.
            QVERIFY2(r.splitSampledDenoised() < kSampledBound, what);
            QVERIFY2(r.splitSampledDenoised() <= r.splitDenoised() + 0.5 * r.referenceNoise, what);
            if (sunset && metal)
                QVERIFY2(r.splitSampledDenoised() < 0.5 * r.splitDenoised(), what);
            // The split never makes the image worse (within the reference's noise).
            QVERIFY2(r.splitDenoised() <= r.unsplitDenoised() + 0.5 * r.referenceNoise, what);
            if (!sunset) // a dominant sun: the split is what brings the error down, by far
                QVERIFY2(r.splitDenoised() < 0.3 * r.unsplitDenoised(), what);
            // Where the error is: the two parts add up to it, and the sun's own part stays small (it
            // holds both references' noise); sunset.exr's metals are off in their remaining environment.
            QVERIFY2(r.hasBreakdown, what);
            QVERIFY2(r.breakdown.sun < 0.04, what);
            if (sunset && metal)
                QVERIFY2(r.breakdown.remaining > 0.9 * r.splitDenoised() && r.breakdown.remaining > 0.04, what);
        }
    }

private slots:
    void initTestCase()
    {
        m_context = test::requireContext();
        std::string error;
        auto sunset = loadHdri(test::resourcePath("hdri/sunset.exr"), nullptr, &error);
        QVERIFY2(sunset, error.c_str());
        m_environments = sunSplitEnvironments("sunset.exr", std::move(*sunset));
        QCOMPARE(m_environments.size(), size_t(3));
    }

    void sunsetHdri() { measure(0); }
    void syntheticHalfDegreeSun() { measure(1); }
    void syntheticThreeDegreeSun() { measure(2); }
};

// Each environment's reference takes minutes on a shared llvmpipe: more than QtTest's default 5 minute
// watchdog when the machine is busy.
int main(int argc, char** argv)
{
    qputenv("QTEST_FUNCTION_TIMEOUT", "1500000");
    QCoreApplication app(argc, argv);
    SunSplitAccuracyTest test;
    return QTest::qExec(&test, argc, argv);
}

#include "test_sun_split_accuracy.moc"
