// The GPU IBL bake against analytic results and the CPU references (renderer/math/ibl_reference.h).
// Each check prints samples, milliseconds and the error it found, so the log reads as error vs cost.
#include "support/test_support.h"

#include "ibl/bake_output.h"
#include "ibl/bake_validation.h"
#include "ibl/brdf_lut.h"
#include "ibl/ibl_baker.h"
#include "math/brdf_lut_reference.h"
#include "math/cube_map.h"
#include "math/ibl_reference.h"
#include "math/lat_long.h"

#include <QTest>

#include <cmath>

using namespace lookbench;

namespace {

HdrImage makeImage(int w, int h, const std::function<glm::vec3(const glm::dvec3&)>& radiance)
{
    return makeHdrImage(w, h, [&](int x, int y) { return radiance(latLongPixelDirection(x, y, w, h)); });
}

BakeSettings smallSettings()
{
    BakeSettings s;
    s.cubeSize = 64;
    s.prefilterSize = 64;
    s.prefilterSamples = 64;
    s.irradianceSize = 16;
    s.irradianceSourceSize = 16;
    return s;
}

double solidAngleMean(const std::vector<glm::vec3>& texels, int size, int channel)
{
    double sum = 0.0, weight = 0.0;
    for (int face = 0; face < 6; ++face)
        for (int y = 0; y < size; ++y)
            for (int x = 0; x < size; ++x) {
                const double w = cubeTexelSolidAngle(x, y, size);
                sum += w * texels[(size_t(face) * size + y) * size + x][channel];
                weight += w;
            }
    return sum / weight;
}

bool allFinite(const std::vector<glm::vec3>& texels)
{
    for (const auto& t : texels)
        if (!std::isfinite(t.r) || !std::isfinite(t.g) || !std::isfinite(t.b) || t.r < 0 || t.g < 0 || t.b < 0)
            return false;
    return true;
}

double totalMs(const std::vector<PassReport>& reports)
{
    double ms = 0.0;
    for (const auto& r : reports)
        ms += r.gpuMs;
    return ms;
}

} // namespace

class IblBakeTest : public QObject {
    Q_OBJECT
    std::unique_ptr<HeadlessContext> m_context;
    std::unique_ptr<ShaderLibrary> m_shaders;
    std::unique_ptr<IblBaker> m_baker;

private slots:
    void initTestCase()
    {
        m_context = test::requireContext();
        m_shaders = std::make_unique<ShaderLibrary>();
        m_baker = std::make_unique<IblBaker>(*m_shaders);
    }
    void cleanupTestCase()
    {
        m_baker.reset();
        m_shaders.reset();
        m_context.reset();
    }

    // A constant environment L must come back as L from every pass (white furnace of the bake).
    void constantEnvironment_data()
    {
        QTest::addColumn<int>("method");
        QTest::newRow("sh9") << int(IrradianceMethod::SphericalHarmonics);
        QTest::newRow("convolution") << int(IrradianceMethod::CosineConvolution);
    }
    void constantEnvironment()
    {
        QFETCH(int, method);
        const glm::vec3 L(0.25f, 1.0f, 3.0f);
        BakeSettings s = smallSettings();
        s.irradianceMethod = IrradianceMethod(method);
        std::vector<PassReport> reports;
        const auto maps = m_baker->bake(makeImage(128, 64, [&](auto) { return L; }), s, &reports);
        double worst = 0.0;
        for (const auto& t : readCubeLevel(maps.irradiance.id(), 0, maps.irradianceSize))
            worst = std::max(worst, double(glm::length(glm::dvec3(t) - glm::dvec3(L))));
        qInfo("irradiance (%s): %lld samples, %.2f ms, max error %.2e", QTest::currentDataTag(),
              reports[1].samples, reports[1].gpuMs, worst);
        QVERIFY2(worst <= 1e-3, qPrintable(QString::number(worst)));
        for (int m = 0; m < maps.prefilterLevels; ++m) {
            const int size = maps.prefilterSize >> m;
            double e = 0.0;
            for (const auto& t : readCubeLevel(maps.prefiltered.id(), m, size))
                e = std::max(e, double(glm::length(glm::dvec3(t) - glm::dvec3(L))));
            qInfo("prefilter mip %d: %d samples, %.2f ms, max error %.2e", m, s.prefilterSamples,
                  reports[2 + m].gpuMs, e);
            QVERIFY2(e <= 1e-3, qPrintable(QString("mip %1: %2").arg(m).arg(e)));
        }
    }

    // L(w) = a + b dot(d, w) with d off every axis: irradiance a + 2/3 b dot(d, n) within 1%, prefilter
    // a + b c(r) dot(d, R) within 3% (CONVENTIONS.md). Frame bugs at n = +-Y show only off-axis.
    void linearEnvironment_data()
    {
        QTest::addColumn<double>("b");
        // a = 1: b = 0.9 spans 0.1..1.9, the dim side is where relative errors grow.
        for (double b : {0.0, 0.3, 0.5, 0.7, 0.9})
            QTest::newRow(qPrintable(QString("b=%1a").arg(b))) << b;
    }
    void linearEnvironment()
    {
        QFETCH(double, b);
        const glm::dvec3 d = glm::normalize(glm::dvec3(0.3, 0.5, -0.8));
        const double a = 1.0;
        const HdrImage image = makeImage(512, 256, [&](const glm::dvec3& w) { return glm::vec3(float(a + b * glm::dot(d, w))); });
        BakeSettings s = smallSettings();
        s.cubeSize = 128;
        s.prefilterSize = 128;
        std::vector<PassReport> reports;
        const auto maps = m_baker->bake(image, s, &reports);

        double worst = 0.0;
        const int isize = maps.irradianceSize;
        const auto irr = readCubeLevel(maps.irradiance.id(), 0, isize);
        for (int f = 0; f < 6; ++f)
            for (int y = 0; y < isize; ++y)
                for (int x = 0; x < isize; ++x) {
                    const double expected = a + 2.0 / 3.0 * b * glm::dot(d, cubeTexelDirection(f, x, y, isize));
                    worst = std::max(worst, std::abs(irr[(size_t(f) * isize + y) * isize + x].g - expected) / expected);
                }
        qInfo("irradiance SH9: %lld samples, %.2f ms, max relative error %.3f%%", reports[1].samples, reports[1].gpuMs,
              100 * worst);
        QVERIFY2(worst <= 0.01, qPrintable(QString::number(worst)));

        double worstMip = 0.0;
        for (int m = 0; m < maps.prefilterLevels; ++m) {
            const int size = maps.prefilterSize >> m;
            const double r = double(m) / (maps.prefilterLevels - 1);
            const double c = prefilterLinearFactor(r);
            const auto texels = readCubeLevel(maps.prefiltered.id(), m, size);
            double e = 0.0;
            for (int f = 0; f < 6; ++f)
                for (int y = 0; y < size; ++y)
                    for (int x = 0; x < size; ++x) {
                        const double expected = a + b * c * glm::dot(d, cubeTexelDirection(f, x, y, size));
                        e = std::max(e, std::abs(texels[(size_t(f) * size + y) * size + x].g - expected) / expected);
                    }
            qInfo("prefilter mip %d (r=%.3f, c=%.4f): %lld samples, %.2f ms, max relative error %.3f%%", m, r, c,
                  reports[2 + m].samples, reports[2 + m].gpuMs, 100 * e);
            worstMip = std::max(worstMip, e);
        }
        QVERIFY2(worstMip <= 0.03, qPrintable(QString::number(worstMip)));
    }

    // The same bound in the files `lookbench bake` writes: each lat-long texel of prefilter_<m>.exr
    // against a + b c(r) dot(d, w) at that texel's own direction (no resampling of coarse cube mips).
    void linearEnvironmentInBakeFiles()
    {
        const glm::dvec3 d = glm::normalize(glm::dvec3(0.3, 0.5, -0.8));
        const double a = 1.0, b = 0.9;
        const HdrImage image = makeImage(512, 256, [&](const glm::dvec3& w) { return glm::vec3(float(a + b * glm::dot(d, w))); });
        BakeSettings s = smallSettings();
        s.cubeSize = 128;
        s.prefilterSize = 128;
        std::vector<PassReport> reports;
        const auto maps = m_baker->bake(image, s, &reports);
        test::TempDir dir;
        const std::string folder = dir.file("bake");
        QCOMPARE(QString::fromStdString(writeBakeOutput(*m_baker, maps, reports, BakeOutputInfo{"linear", {}, s, "", {}, ""}, folder)),
                 QString());
        for (int m = 0; m < maps.prefilterLevels; ++m) {
            const double c = prefilterLinearFactor(double(m) / (maps.prefilterLevels - 1));
            std::string error;
            const auto level = loadHdri(folder + "/prefilter_" + std::to_string(m) + ".exr", nullptr, &error);
            QVERIFY2(level, error.c_str());
            double e = 0.0;
            for (int y = 0; y < level->height; ++y)
                for (int x = 0; x < level->width; ++x) {
                    const double expected = a + b * c * glm::dot(d, latLongPixelDirection(x, y, level->width, level->height));
                    e = std::max(e, std::abs(level->at(x, y).g - expected) / expected);
                }
            qInfo("prefilter_%d.exr (%dx%d): max relative error %.3f%%", m, level->width, level->height, 100 * e);
            QVERIFY2(e <= 0.03, qPrintable(QString("prefilter_%1.exr: %2").arg(m).arg(e)));
        }
    }

    // Prefiltering redistributes light over the lobe but must not create or lose energy.
    void prefilterPreservesMean()
    {
        const glm::dvec3 s1 = glm::normalize(glm::dvec3(0.6, 0.7, 0.2)), s2 = glm::normalize(glm::dvec3(-0.5, -0.2, 0.8));
        const HdrImage image = makeImage(512, 256, [&](const glm::dvec3& w) {
            return glm::vec3(float(0.2 + 2.0 * std::pow(std::max(0.0, glm::dot(w, s1)), 4.0)),
                             float(0.3 + 1.0 * std::pow(std::max(0.0, glm::dot(w, s2)), 2.0)), 0.5f);
        });
        BakeSettings s = smallSettings();
        s.cubeSize = 128;
        s.prefilterSize = 128;
        const auto maps = m_baker->bake(image, s);
        const double source = solidAngleMean(readCubeLevel(maps.environment.id(), 0, 128), 128, 0);
        for (int m = 0; m < maps.prefilterLevels; ++m) {
            const int size = maps.prefilterSize >> m;
            const double mean = solidAngleMean(readCubeLevel(maps.prefiltered.id(), m, size), size, 0);
            qInfo("prefilter mip %d: mean %.5f vs source %.5f (%.3f%%)", m, mean, source, 100 * (mean / source - 1));
            QVERIFY2(std::abs(mean / source - 1.0) <= 0.01, qPrintable(QString("mip %1").arg(m)));
        }
    }

    // The error report of a real bake: against brute-force references from the source itself.
    void bakeErrorsAgainstReference()
    {
        const glm::dvec3 s1 = glm::normalize(glm::dvec3(0.2, 0.9, 0.3));
        const HdrImage image = makeImage(256, 128, [&](const glm::dvec3& w) {
            return glm::vec3(float(0.5 + 3.0 * std::pow(std::max(0.0, glm::dot(w, s1)), 8.0)));
        });
        BakeSettings s = smallSettings();
        std::vector<PassReport> reports;
        const auto maps = m_baker->bake(image, s, &reports);
        measureBakeErrors(image, maps, s, reports, 32);
        for (const auto& r : reports) {
            qInfo("%-12s %lld samples, %.2f ms: max abs %.3e, RMS %.3e, max rel %.2f%%", r.name.c_str(), r.samples,
                  r.gpuMs, r.maxAbsError, r.rmsError, 100 * r.maxRelError);
            QVERIFY(r.maxAbsError >= 0.0);
            // 64 GGX samples with filtered importance sampling on a 64^2 cube keep every pass within 6% of
            // the brute-force reference on a 7:1 lobe (measured 0.1% to 5.3%); more samples or a larger
            // cube lower it (see `lookbench report`).
            QVERIFY2(r.maxRelError <= 0.06, qPrintable(QString::fromStdString(r.name)));
        }
    }

    // A wide HDRI is box-reduced on the CPU to the level the cube reads before it is uploaded
    // (image/box_downsample.h). Pixel-wide stripes (0 and 2, mean 1) alias to 0 or 2 if any step
    // point-samples instead of averaging; against the reference pyramid the cube must stay within
    // 2% (smooth inputs land near 0.1%; the 2% allows the reference's nearest-level read at a
    // fractional LOD).
    void wideSourceIsAveragedNotPointSampled_data()
    {
        QTest::addColumn<int>("width");
        QTest::newRow("4096x2048 (LOD 4)") << 4096;
        QTest::newRow("3000x1500 (LOD 3.55, not a power of two)") << 3000;
    }
    void wideSourceIsAveragedNotPointSampled()
    {
        QFETCH(int, width);
        const int height = width / 2;
        HdrImage image = makeImage(width, height, [](const glm::dvec3& w) { return glm::vec3(float(1.0 + 0.3 * w.y)); });
        for (int y = 0; y < height; ++y)
            for (int x = 0; x < width; ++x)
                image.at(x, y) *= float(2 * (x & 1));
        BakeSettings s = smallSettings();
        std::vector<PassReport> reports;
        const auto maps = m_baker->bake(image, s, &reports);
        measureBakeErrors(image, maps, s, reports, 64);
        const PassReport& env = reports[0];
        qInfo("%s into a %d cube: %.2f ms, max abs %.3e, max rel %.3f%%", QTest::currentDataTag(), s.cubeSize, env.gpuMs,
              env.maxAbsError, 100 * env.maxRelError);
        QCOMPARE(QString::fromStdString(env.name), QString("environment"));
        QVERIFY2(env.maxRelError <= 0.02, qPrintable(QString::number(env.maxRelError)));
    }

    // Stiff inputs: finite, non-negative output everywhere, no crash.
    void stiffInputs_data()
    {
        QTest::addColumn<int>("width");
        QTest::addColumn<int>("height");
        QTest::addColumn<int>("kind");
        QTest::newRow("sun 1e6 single texel") << 1024 << 512 << 0;
        QTest::newRow("1x1") << 1 << 1 << 1;
        QTest::newRow("2x1") << 2 << 1 << 1;
        QTest::newRow("all black") << 64 << 32 << 2;
        QTest::newRow("8192x4096") << 8192 << 4096 << 1;
    }
    void stiffInputs()
    {
        QFETCH(int, width);
        QFETCH(int, height);
        QFETCH(int, kind);
        HdrImage image = makeImage(width, height, [&](const glm::dvec3& w) {
            return kind == 2 ? glm::vec3(0.0f) : glm::vec3(0.5f + 0.25f * float(w.y), 0.5f, 0.5f);
        });
        if (kind == 0)
            image.at(width / 3, height / 4) = glm::vec3(1e6f);
        BakeSettings s;
        std::vector<PassReport> reports;
        const auto maps = m_baker->bake(image, s, &reports);
        QVERIFY(allFinite(readCubeLevel(maps.environment.id(), 0, maps.environmentSize)));
        QVERIFY(allFinite(readCubeLevel(maps.irradiance.id(), 0, maps.irradianceSize)));
        for (int m = 0; m < maps.prefilterLevels; ++m)
            QVERIFY2(allFinite(readCubeLevel(maps.prefiltered.id(), m, maps.prefilterSize >> m)),
                     qPrintable(QString("mip %1").arg(m)));
        measureBakeErrors(image, maps, s, reports, 16);
        double worstRel = 0.0;
        for (const auto& r : reports)
            worstRel = std::max(worstRel, r.maxRelError);
        qInfo("%s: bake %.1f ms, finite; worst pass error vs reference %.2f%% (relative, floor 1e-3 of the mean)",
              QTest::currentDataTag(), totalMs(reports), 100 * worstRel);
        // Smooth sources (1x1, 2x1, 8192x4096) land within 2% of the reference on every pass; the
        // single-texel sun is the point source 64 prefilter samples cannot resolve (see docs/ibl.md).
        if (kind == 1)
            QVERIFY2(worstRel <= 0.02, qPrintable(QString::number(worstRel)));
        if (kind == 2)
            QCOMPARE(solidAngleMean(readCubeLevel(maps.prefiltered.id(), 3, maps.prefilterSize >> 3),
                                    maps.prefilterSize >> 3, 0), 0.0);
    }

    // The GPU LUT pass and its CPU twin compute the same sums: they agree to float precision.
    void brdfLutGpuMatchesCpu()
    {
        double ms = 0.0;
        const int size = 32;
        const auto gpu = m_baker->computeBrdfLutOnGpu(size, 256, &ms);
        const auto cpu = computeBrdfLut(size, 256);
        double worst = 0.0;
        for (size_t i = 0; i < gpu.size(); ++i)
            worst = std::max(worst, double(std::abs(gpu[i] - cpu[i])));
        qInfo("brdf_lut GPU vs CPU: %dx%d, 256 samples, %.2f ms, max abs difference %.2e", size, size, ms, worst);
        // Float against double over 256 terms: a few ulp of values <= 1.
        QVERIFY2(worst <= 1e-4, qPrintable(QString::number(worst)));
    }

    // The embedded table (build time, 1024 visible-normal samples) against 2^18 half-vector samples.
    void brdfLutAccuracy()
    {
        const PassReport r = measureBrdfLutError(64);
        qInfo("brdf_lut: %lld samples, max abs error %.2e, RMS %.2e vs 2^18-sample reference", r.samples, r.maxAbsError,
              r.rmsError);
        QVERIFY2(r.maxAbsError <= 2e-3, qPrintable(QString::number(r.maxAbsError)));
    }

    void brdfLutCorners()
    {
        auto near = [](glm::dvec2 v, double a, double b) { return std::abs(v.x - a) <= 2e-3 && std::abs(v.y - b) <= 2e-3; };
        QVERIFY(near(integrateBrdfLut(1.0, 0.0, 1024), 1.0, 0.0));
        const glm::dvec2 rough = integrateBrdfLut(1.0, 1.0, 1u << 16);
        QVERIFY2(near(rough, 0.3068, 0.0), qPrintable(QString("%1 %2").arg(rough.x).arg(rough.y)));
        for (double mu : {0.004, 0.1, 0.5, 0.9, 1.0}) {
            const double f = std::pow(1.0 - mu, 5.0);
            QVERIFY(near(integrateBrdfLut(mu, 0.0, 64), 1.0 - f, f));
        }
        int size = 0;
        const auto& table = BrdfLut::table(&size);
        for (int x = 0; x < size; x += 7) {
            const double mu = brdfLutNdotV(x, size);
            const double f = std::pow(1.0 - mu, 5.0);
            const double A = table[size_t(x) * 2], B = table[size_t(x) * 2 + 1];
            // Row 0 holds roughness 1/256, not 0: its G still darkens grazing texels by up to 0.4%.
            QVERIFY2(std::abs(A - (1.0 - f)) <= 5e-3 && std::abs(B - f) <= 5e-3,
                     qPrintable(QString("NdotV %1: %2 %3").arg(mu).arg(A).arg(B)));
        }
    }
};

QTEST_GUILESS_MAIN(IblBakeTest)
#include "test_ibl_bake.moc"
