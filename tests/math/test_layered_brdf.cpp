// The layered lobes' CPU reference (math/layered_brdf.h): the sheen albedo table against a brute
// force integral, the specular extension's F0/F90, each lobe's formula at known points, and the
// white furnace of the layered BRDF per lobe and all together, for dielectric and metal bases at
// roughness 0..1: the layering may absorb, never create energy.
#include "math/brdf_lut_reference.h"
#include "math/constants.h"
#include "math/layered_brdf.h"
#include "math/sheen_dominant_direction.h"

#include <QTest>

#include <algorithm>
#include <cmath>

using namespace lookbench;
using namespace lookbench::brdf;

namespace {

// A white base (dielectric IOR 1.5 or metal) at roughness r, with the reference's multiple
// scattering compensation 1 + f0 (1 / Ess - 1) (Ess from the BRDF LUT's integral).
LayeredSurface whiteBase(bool metal, double r, double NdotV)
{
    LayeredSurface s;
    s.base.perceptualRoughness = std::clamp(r, 0.03, 1.0);
    s.base.f0 = metal ? glm::dvec3(1.0) : glm::dvec3(0.04);
    s.base.diffuseColor = metal ? glm::dvec3(0.0) : glm::dvec3(1.0);
    const glm::dvec2 ab = integrateBrdfLut(NdotV, s.base.perceptualRoughness, 1024);
    s.base.specularCompensation = glm::dvec3(1.0) + s.base.f0 * (1.0 / std::max(ab.x + ab.y, 1e-4) - 1.0);
    return s;
}

const std::vector<float>& table()
{
    static const std::vector<float> t = computeSheenLutTables(kSheenLutSize, kSheenLutSteps).albedo;
    return t;
}

enum Lobes { BaseOnly = 0, Coat = 1, Sheen = 2, Specular = 4, All = 7 };

void addLobes(LayeredSurface& s, int lobes, double r)
{
    if (lobes & Coat) {
        s.clearcoat = 1.0;
        s.clearcoatRoughness = std::clamp(r, 0.03, 1.0);
    }
    if (lobes & Sheen) {
        s.sheenColor = glm::dvec3(1.0);
        s.sheenRoughness = std::clamp(r, kMinSheenRoughness, 1.0);
    }
    if ((lobes & Specular) && s.base.diffuseColor.r > 0.0) {
        const DielectricSpecular d = dielectricSpecular(1.5, 0.5, glm::dvec3(1.0, 0.5, 0.25));
        s.base.f0 = d.f0;
        s.f90 = glm::dvec3(d.f90);
    }
}

} // namespace

class LayeredBrdfTest : public QObject {
    Q_OBJECT
private slots:
    // The table the GPU samples (a 48^2 midpoint grid per texel) against a 512^2 grid, on what the
    // shading uses, min(E, 1): within 1e-2 everywhere (8.8e-3 measured, at the low-roughness ridge;
    // 1 % of the sheen's albedo, under 0.3 % of a fully sheened pixel's value). The raw E passes 1 at grazing
    // for low roughness (the Charlie lobe with Neubelt's visibility is not energy conserving there),
    // which is why the lobe is normalised by 1 / max(E, 1).
    void sheenLutMatchesBruteForce()
    {
        const std::vector<float> table = computeSheenLutTables(kSheenLutSize, kSheenLutSteps).albedo;
        double worst = 0.0, largest = 0.0;
        for (int y = 0; y < kSheenLutSize; y += 3)
            for (int x = 0; x < kSheenLutSize; x += 3) {
                const double ref =
                    integrateSheenAlbedo(brdfLutNdotV(x, kSheenLutSize), brdfLutRoughness(y, kSheenLutSize), 512);
                const double got = table[size_t(y) * kSheenLutSize + size_t(x)];
                QVERIFY(std::isfinite(got) && got >= 0.0);
                worst = std::max(worst, std::abs(std::min(got, 1.0) - std::min(ref, 1.0)));
                largest = std::max(largest, ref);
            }
        qInfo("sheen LUT %dx%d, %d^2 grid: worst |min(E,1) - 512^2 reference| %.2e; largest raw E %.3f", kSheenLutSize,
              kSheenLutSize, kSheenLutSteps, worst, largest);
        QVERIFY2(worst < 1e-2, qPrintable(QString::number(worst)));
        // The table's bilinear lookup at a texel centre is that texel.
        QCOMPARE(sampleSheenLut(table, kSheenLutSize, brdfLutNdotV(5, kSheenLutSize), brdfLutRoughness(7, kSheenLutSize)),
                 double(table[7 * kSheenLutSize + 5]));
        // Normal incidence, roughness 1: E = integral of D_charlie V cos, 0.1414 (a 2000^2 grid, measured).
        QVERIFY(std::abs(integrateSheenAlbedo(1.0, 1.0, 256) - 0.1414) < 1e-3);
    }

    // The sheen's environment lookup direction (math/sheen_dominant_direction.h): the table, read
    // bilinearly between its texels as the GPU does, against the centroid of the lobe from a finer
    // grid (96 steps) at NdotV and roughness between texel centres, where the lobe reflects anything
    // (E > 1e-3; not so for a low ridge seen from near N). And what that buys: for linear
    // environments a + b dot(d, w) with b = 0.9 a, the irradiance read there (a + 2/3 b dot(d, D),
    // CONVENTIONS.md) against the lobe's own integral, relative to it, compared with reading at N.
    // The C++ path only: the GLSL twin and the texture's layout are checked on the GPU by
    // renderer_test_lobes_reference (the sheen in the studio, docs/lobe-sheen.md).
    void sheenDirectionPointsAtTheLobe()
    {
        const int size = kSheenLutSize;
        const std::vector<float> directions = computeSheenLutTables(size, kSheenLutSteps).directionSine;
        double worst = 0.0, sumSq = 0.0, widest = 0.0, errorAtD = 0.0, errorAtN = 0.0;
        int n = 0, lit = 0;
        const glm::dvec3 N(0.0, 0.0, 1.0);
        for (double NdotV : {0.03, 0.11, 0.26, 0.47, 0.68, 0.85, 0.97})
            for (double r : {0.13, 0.29, 0.42, 0.61, 0.77, 0.93}) {
                const glm::dvec3 V(std::sqrt(1.0 - NdotV * NdotV), 0.0, NdotV);
                const SheenMoments moments = integrateSheenMoments(NdotV, r, 96);
                const glm::dvec3 m = moments.centroid;
                const double E = moments.albedo;
                const glm::dvec3 centroid = glm::normalize(m);
                const glm::dvec3 D = sheenDominantDirection(N, V, sampleSheenLut(directions, size, NdotV, r));
                if (E < 1e-3) // a low ridge seen from near N sends almost nothing back: no direction to find
                    continue;
                const double angle = std::acos(std::clamp(glm::dot(D, centroid), -1.0, 1.0)) * 180.0 / kPi;
                worst = std::max(worst, angle);
                sumSq += angle * angle;
                widest = std::max(widest, std::acos(centroid.z) * 180.0 / kPi);
                ++n;
                for (int k = 0; k < 16; ++k) { // directions d around the sphere
                    const double phi = 2.0 * kPi * (k + 0.5) / 16.0, z = 1.0 - 2.0 * ((k * 7) % 16 + 0.5) / 16.0;
                    const glm::dvec3 d(std::sqrt(1.0 - z * z) * std::cos(phi), std::sqrt(1.0 - z * z) * std::sin(phi), z);
                    const double a = 1.0, b = 0.9;
                    const double truth = a * E + b * glm::dot(d, m);
                    const auto irradianceAt = [&](const glm::dvec3& w) { return E * (a + 2.0 / 3.0 * b * glm::dot(d, w)); };
                    errorAtD += std::pow(irradianceAt(D) / truth - 1.0, 2.0);
                    errorAtN += std::pow(irradianceAt(N) / truth - 1.0, 2.0);
                    ++lit;
                }
            }
        const double rms = std::sqrt(sumSq / n);
        errorAtD = std::sqrt(errorAtD / lit);
        errorAtN = std::sqrt(errorAtN / lit);
        qInfo("sheen lookup direction against the lobe's centroid: RMS %.2f deg, worst %.2f deg (the centroid up to "
              "%.1f deg from N); linear environments, b = 0.9 a: relative RMS %.4f at D, %.4f at N",
              rms, worst, widest, errorAtD, errorAtN);
        QVERIFY(widest > 60.0); // the lobe does lean far from N: the test is not trivial
        // Measured 0.45 deg RMS, 1.99 worst; 7.4 % at D against 28 % at N.
        QVERIFY2(rms < 1.0, qPrintable(QString::number(rms)));
        QVERIFY2(worst < 4.0, qPrintable(QString::number(worst)));
        QVERIFY2(errorAtD < 0.5 * errorAtN, qPrintable(QString::number(errorAtD)));
    }

    // Charlie's distribution is normalised: integral of D(h) cos(theta_h) over the hemisphere = 1.
    void charlieIsNormalised()
    {
        for (double alpha : {0.01, 0.1, 0.5, 1.0}) {
            constexpr int kSteps = 20000;
            double sum = 0.0;
            for (int i = 0; i < kSteps; ++i) {
                const double theta = (i + 0.5) / kSteps * kPi / 2.0;
                sum += distributionCharlie(std::cos(theta), alpha) * std::cos(theta) * std::sin(theta);
            }
            sum *= kTwoPi * (kPi / 2.0) / kSteps;
            qInfo("Charlie alpha %.2f: integral of D cos %.6f", alpha, sum);
            QVERIFY2(std::abs(sum - 1.0) < 1e-3, qPrintable(QString::number(sum)));
        }
    }

    void specularExtensionF0F90()
    {
        const DielectricSpecular plain = dielectricSpecular(1.5, 1.0, glm::dvec3(1.0));
        QCOMPARE(plain.f0.r, 0.04);
        QCOMPARE(plain.f90, 1.0);
        const DielectricSpecular tinted = dielectricSpecular(1.5, 0.5, glm::dvec3(1.0, 0.5, 0.0));
        QVERIFY(glm::all(glm::lessThan(glm::abs(tinted.f0 - glm::dvec3(0.02, 0.01, 0.0)), glm::dvec3(1e-15))));
        QCOMPARE(tinted.f90, 0.5);
        // F0 is clamped at 1 before the weight (KHR_materials_specular: min(f0 * colour, 1)).
        QCOMPARE(dielectricSpecular(4.0, 1.0, glm::dvec3(1e6)).f0, glm::dvec3(1.0));
        QCOMPARE(fresnelSchlick90(1.0, glm::dvec3(0.02), glm::dvec3(0.5)), glm::dvec3(0.02));
        QCOMPARE(fresnelSchlick90(0.0, glm::dvec3(0.02), glm::dvec3(0.5)), glm::dvec3(0.5));
    }

    // At factor 0 / black sheen the layered BRDF is the base's, bit for bit.
    void lobesAtDefaultLeaveTheBase()
    {
        LayeredSurface s = whiteBase(false, 0.4, 0.6);
        const glm::dvec3 N(0, 0, 1), V = glm::normalize(glm::dvec3(0.5, 0.1, 0.8)), L = glm::normalize(glm::dvec3(-0.3, 0.2, 0.9));
        const glm::dvec3 base = layeredBrdfCosine(s, 0.3, 0.1, N, N, V, L);
        s.clearcoatRoughness = 0.5;
        s.sheenRoughness = 0.5;
        QCOMPARE(layeredBrdfCosine(s, 0.3, 0.1, N, N, V, L), base);
        s.clearcoat = 1.0;
        const double Ec = clearcoatAlbedo(V.z, 0.5);
        const glm::dvec3 coated = layeredBrdfCosine(s, 0.3, Ec, N, N, V, L);
        QVERIFY(coated != base);
        // The base is dimmed by exactly 1 - E_coat, the coat's lobe added on top.
        const glm::dvec3 coatOnly(clearcoatBrdfCosine(0.5, smithKIbl(0.5), N, V, L));
        QVERIFY(glm::all(glm::lessThan(glm::abs(coated - (base * (1.0 - Ec) + coatOnly)), glm::dvec3(1e-12))));
        // A smooth coat's albedo is glTF's Fresnel F_coat(NdotV) (within the LUT integral's 1e-3).
        for (double mu : {0.3, 0.6, 1.0}) {
            const double Fc = 0.04 + 0.96 * std::pow(1.0 - mu, 5.0);
            QVERIFY2(std::abs(clearcoatAlbedo(mu, 0.03) - Fc) < 2e-3, qPrintable(QString::number(mu)));
        }
    }

    // The white furnace of the layering on the CPU: radiance 1 everywhere, the stack's albedo at
    // several view angles with the true coat and sheen lobes integrated independently of the tables
    // the layering weights them by. [0.8, 1 + 5e-3]: the upper tolerance is the coat estimator's
    // (2^16 GGX half vectors against the 1024 visible normals of its albedo: ~2e-3 at NdotV = 0.05,
    // measured) plus the sheen table's quadrature (8.8e-3 of min(E, 1) at worst, times the sheen's share).
    // (The reference mode's base BRDF itself is not in this balance: its (1 - F(VdotH)) Lambert term
    // is not coupled to the specular albedo and reflects up to 1.7 at grazing, measured; the split
    // sum's base albedo is what real time and the GPU furnace use.)
    void whiteFurnacePerLobe_data()
    {
        QTest::addColumn<int>("lobes");
        QTest::addColumn<bool>("metal");
        QTest::addColumn<double>("roughness");
        const std::pair<int, const char*> lobes[] = {
            {BaseOnly, "base"}, {Coat, "coat"}, {Sheen, "sheen"}, {Specular, "specular"}, {All, "all"}};
        for (const auto& [l, name] : lobes)
            for (bool metal : {false, true})
                for (double r : {0.0, 0.25, 0.5, 0.75, 1.0})
                    QTest::addRow("%s %s r=%.2f", name, metal ? "metal" : "dielectric", r) << l << metal << r;
    }
    void whiteFurnacePerLobe()
    {
        QFETCH(int, lobes);
        QFETCH(bool, metal);
        QFETCH(double, roughness);
        double lo = 1e9, hi = -1e9;
        for (double NdotV : {0.05, 0.2, 0.5, 0.8, 1.0}) {
            LayeredSurface s = whiteBase(metal, roughness, NdotV);
            addLobes(s, lobes, roughness);
            const double E = sampleSheenLut(table(), kSheenLutSize, NdotV, s.sheenRoughness);
            const glm::dvec3 a = layeredFurnaceAlbedo(s, NdotV, E, 1u << 16);
            for (int c = 0; c < 3; ++c) {
                QVERIFY(std::isfinite(a[c]));
                lo = std::min(lo, a[c]);
                hi = std::max(hi, a[c]);
            }
        }
        qInfo("CPU furnace lobes %d %s r=%.2f: min %.4f max %.4f", lobes, metal ? "metal" : "dielectric", roughness,
              lo, hi);
        QVERIFY2(hi <= 1.0 + 5e-3, qPrintable(QString::number(hi)));
        QVERIFY2(lo >= 0.8, qPrintable(QString::number(lo)));
    }

    // Extreme inputs give finite values: grazing views, roughness 0, light at the horizon.
    void extremesAreFinite()
    {
        LayeredSurface s = whiteBase(false, 0.0, 1e-4);
        addLobes(s, All, 0.0);
        const glm::dvec3 N(0, 0, 1);
        for (const glm::dvec3& V : {glm::dvec3(1, 0, 0), glm::dvec3(0, 0, 1)})
            for (const glm::dvec3& L : {glm::dvec3(-1, 0, 0), glm::dvec3(0, 0, 1), glm::dvec3(1, 0, 0)}) {
                const glm::dvec3 f = layeredBrdfCosine(s, 0.5, 0.2, N, N, V, L);
                QVERIFY(std::isfinite(f.r) && std::isfinite(f.g) && std::isfinite(f.b));
            }
        QVERIFY(std::isfinite(integrateSheenAlbedo(0.0, 0.0, 64)));
    }
};

QTEST_APPLESS_MAIN(LayeredBrdfTest)
#include "test_layered_brdf.moc"
