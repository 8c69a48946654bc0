// Issue 22's sun split on the layered lobes (bench/sun_split_accuracy.h, docs/hdri-sun.md): a red paint
// under a clear coat (coat roughness 0.1 / 0.5 / 0.9) and a dark velvet with a white sheen (sheen
// roughness 0.1 / 0.5 / 0.9), the real-time preview sphere against the reference mode, with and without
// the split, on sunset.exr and the two synthetic sun-and-sky environments. Every figure is printed
// first; the bounds are the measured values rounded up (docs/hdri-sun.md has the table). Before the
// split sun lit these lobes, the split was 4.6-9.3 % off for the coat and 12-63 % for the sheen on the
// synthetic suns.
#include "bench/sun_split_accuracy.h"
#include "support/headless_renderer.h"
#include "support/test_support.h"

#include <QCoreApplication>
#include <QTest>

using namespace lookbench;
using namespace lookbench::bench;

namespace {
// Without the reference's noise (measured on llvmpipe, 48 x 48): the split 1.4-2.8 % for the coat and
// 1.5-6.0 % for the sheen on the synthetic suns (the sheen's environment term at the rim: docs/lobe-sheen.md),
// unsplit 27-146 %. sunset.exr: the coat 1.4-2.5 %, the sheen 2.3-8.2 % split, 2.6-9.2 % unsplit (the
// sheen's irradiance-times-albedo estimate on its horizon band).
constexpr double kNoiseBound = 0.04;
constexpr double kSyntheticCoatBound = 0.03;
constexpr double kSyntheticSheenBound = 0.07;
constexpr double kSunsetCoatBound = 0.03;
constexpr double kSunsetSheenBound = 0.10;
} // namespace

class SunSplitLayersTest : public QObject {
    Q_OBJECT
    std::unique_ptr<HeadlessContext> m_context;
    std::vector<SunSplitEnvironment> m_environments;

    void measure(size_t index)
    {
        ShaderLibrary shaders;
        SunSplitSettings settings;
        settings.size = 48;
        settings.materials = sunSplitLayeredMaterials();
        const SunSplitReport report = measureSunSplit(shaders, {m_environments[index]}, settings);
        for (const SunSplitRow& r : report.rows)
            qInfo("%-24s %-10s roughness %.1f: unsplit %6.2f %%, split %6.2f %% (reference noise %.2f %%; without it "
                  "%.2f %% and %.2f %%, sampled specular %.2f %%; split vs unsplit real-time %.2f %%; %d pixels)",
                  r.environment.c_str(), r.material.c_str(), double(r.roughness), 100.0 * r.unsplit, 100.0 * r.split,
                  100.0 * r.referenceNoise, 100.0 * r.unsplitDenoised(), 100.0 * r.splitDenoised(),
                  100.0 * r.splitSampledDenoised(), 100.0 * r.splitVsUnsplit, r.pixels);
        for (const SunSplitEnvironmentReport& e : report.environments)
            QVERIFY2(e.found, e.name.c_str());
        for (const SunSplitRow& r : report.rows) {
            const QByteArray what = QByteArray(r.environment.c_str()) + " " + r.material.c_str() + " " +
                                    QByteArray::number(double(r.roughness));
            QVERIFY2(r.pixels > 800, what);
            QVERIFY2(std::isfinite(r.split) && std::isfinite(r.unsplit), what);
            QVERIFY2(r.referenceNoise < kNoiseBound, what);
            const bool sunset = r.environment == "sunset.exr", coat = r.material == "clearcoat";
            const double bound = sunset ? (coat ? kSunsetCoatBound : kSunsetSheenBound)
                                        : (coat ? kSyntheticCoatBound : kSyntheticSheenBound);
            QVERIFY2(r.splitDenoised() < bound, what);
            QVERIFY2(r.splitDenoised() <= r.unsplitDenoised() + 0.5 * r.referenceNoise, what);
            // The base's lobe and the sheen sampled (docs/ibl.md): never worse, within the noise, and
            // every sunset.exr row under 3 % (measured 1.0-2.2 %; the lookup's sheen 6.7-8.2 % there).
            QVERIFY2(r.splitSampledDenoised() <= r.splitDenoised() + 0.5 * r.referenceNoise, what);
            if (r.environment == "sunset.exr")
                QVERIFY2(r.splitSampledDenoised() < 0.03, what);
            if (!sunset)
                QVERIFY2(r.splitDenoised() < 0.3 * r.unsplitDenoised(), what);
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

int main(int argc, char** argv)
{
    qputenv("QTEST_FUNCTION_TIMEOUT", "1500000");
    QCoreApplication app(argc, argv);
    SunSplitLayersTest test;
    return QTest::qExec(&test, argc, argv);
}

#include "test_sun_split_layers.moc"
