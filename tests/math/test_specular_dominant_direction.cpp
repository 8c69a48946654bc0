// The split sum's lookup (docs/ibl.md, "The lookup"): the dominant direction that the prefiltered
// cube is read along (math/specular_dominant_direction.h, GLSL twin specularDominantDirection() in
// shaders/pbr/ibl.glsl) against the centroid of the BRDF lobe it stands for, and the lod between two
// prefilter mips (prefilterLod, twin of iblPrefiltered()). The tables are the embedded ones, read with
// the GPU's bilinear lookup; the centroids come from 16384 visible-normal samples.
#include "math/brdf_lut_reference.h"
#include "math/constants.h"
#include "math/ibl_reference.h"
#include "math/specular_dominant_direction.h"
#include "support/brdf_lut_lookup.h"

#include <QTest>

#include <cmath>

using namespace lookbench;

namespace {

constexpr unsigned kSamples = 16384;

double angleDegrees(const glm::dvec3& a, const glm::dvec3& b)
{
    return std::acos(std::clamp(glm::dot(glm::normalize(a), glm::normalize(b)), -1.0, 1.0)) * 180.0 / kPi;
}

struct Case {
    double NdotV, roughness, f0;
};

// Off the table's texel centres, grazing to normal, roughness 0.05 to 1, dielectric to metal.
std::vector<Case> cases()
{
    std::vector<Case> out;
    for (double NdotV : {0.03, 0.11, 0.27, 0.43, 0.61, 0.79, 0.93})
        for (double roughness : {0.05, 0.17, 0.33, 0.47, 0.58, 0.71, 0.83, 0.96})
            for (double f0 : {0.04, 0.3, 0.95})
                out.push_back({NdotV, roughness, f0});
    return out;
}

struct Lookup {
    glm::dvec3 N{0.0, 0.0, 1.0}, R, centroid, dominant;
};

Lookup lookup(const Case& c)
{
    Lookup l;
    const double s = std::sqrt(1.0 - c.NdotV * c.NdotV);
    l.R = glm::dvec3(-s, 0.0, c.NdotV);
    const SpecularLobeMoments m = integrateSpecularLobeMoments(c.NdotV, c.roughness, kSamples);
    l.centroid = c.f0 * m.a + m.b; // F90 = 1
    const glm::dvec2 ab = test::brdfLutAt(c.NdotV, c.roughness), t = test::dominantMixAt(c.NdotV, c.roughness);
    l.dominant = specularDominantDirection(l.N, l.R, specularDominantMix(t.x, t.y, ab.x, ab.y, c.f0, 1.0));
    return l;
}

} // namespace

class SpecularDominantDirectionTest : public QObject {
    Q_OBJECT
private slots:
    // The table's direction points at the lobe's centroid; R, the split sum's usual lookup, is up to
    // 89 degrees off it (a rough lobe's centroid is N).
    void pointsAtTheLobesCentroid()
    {
        double worst = 0.0, worstR = 0.0, sum = 0.0, worstMetal = 0.0;
        int count = 0;
        for (const Case& c : cases()) {
            const Lookup l = lookup(c);
            const double e = angleDegrees(l.dominant, l.centroid), eR = angleDegrees(l.R, l.centroid);
            if (c.f0 > 0.9)
                worstMetal = std::max(worstMetal, e);
            worst = std::max(worst, e);
            worstR = std::max(worstR, eR);
            sum += e * e;
            ++count;
            QVERIFY2(std::isfinite(e), qPrintable(QString("NdotV %1 r %2").arg(c.NdotV).arg(c.roughness)));
        }
        const double rms = std::sqrt(sum / count);
        qInfo("angle to the centroid: table worst %.3f deg (metal %.3f), RMS %.3f deg; R worst %.1f deg", worst,
              worstMetal, rms, worstR);
        // Measured 9.98 deg worst, 1.54 RMS, metal 1.14: the mean of the two parts' mixes weighted by
        // their energy stands for the mix of their weighted sum, which drifts where the parts point far
        // apart (a dielectric, roughness above 0.7, NdotV below 0.3; R is 37-55 degrees off there).
        QVERIFY(worst < 11.0);
        QVERIFY(rms < 2.0);
        QVERIFY(worstMetal < 1.5);
        QVERIFY(worstR > 60.0);
    }

    // In a linear environment L(w) = a + b dot(d, w) (b = 0.9 a, the steepest), the lobe
    // reflects a E + b dot(d, M) exactly (E = F0 A + B, M the centroid's moment), and the split
    // sum gives E (a + b c(r) dot(d, D)) for lookup direction D. The dominant direction's error is
    // what is left of the lobe's shape (|M| / E against c(r)); R's is far larger.
    void linearEnvironmentsAgreeBetterThanWithR()
    {
        const std::vector<glm::dvec3> directions = fibonacciDirections(64);
        double worst = 0.0, worstR = 0.0, sum = 0.0, sumR = 0.0;
        int count = 0;
        for (const Case& c : cases()) {
            const Lookup l = lookup(c);
            const glm::dvec2 ab = integrateBrdfLut(c.NdotV, c.roughness, kSamples);
            const double E = c.f0 * ab.x + ab.y, factor = prefilterLinearFactor(c.roughness);
            for (const glm::dvec3& d : directions) {
                const double a = 1.0, b = 0.9;
                const double exact = a * E + b * glm::dot(d, l.centroid);
                const double ours = E * (a + b * factor * glm::dot(d, l.dominant));
                const double withR = E * (a + b * factor * glm::dot(d, l.R));
                const double e = std::abs(ours - exact) / exact, eR = std::abs(withR - exact) / exact;
                worst = std::max(worst, e);
                worstR = std::max(worstR, eR);
                sum += e * e;
                sumR += eR * eR;
                ++count;
            }
        }
        const double rms = std::sqrt(sum / count), rmsR = std::sqrt(sumR / count);
        qInfo("linear environments, relative: dominant direction RMS %.4f worst %.4f; R RMS %.4f worst %.4f", rms,
              worst, rmsR, worstR);
        // Measured: RMS 0.034, worst 0.32 (a rough dielectric at grazing); R: 0.23 and 1.50.
        QVERIFY(rms < 0.05);
        QVERIFY(worst < 0.4);
        QVERIFY(rmsR > 0.15);
    }

    void edgeCasesStayFinite()
    {
        for (double NdotV : {0.0, 1e-6, 1.0})
            for (double roughness : {0.0, 0.03, 1.0}) {
                const SpecularLobeMoments m = integrateSpecularLobeMoments(NdotV, roughness, 256);
                const double ta = dominantMixToward(m.a, NdotV), tb = dominantMixToward(m.b, NdotV);
                QVERIFY(std::isfinite(ta) && ta >= -2.0 && ta <= 1.0);
                QVERIFY(std::isfinite(tb) && tb >= -2.0 && tb <= 1.0);
            }
        // No lobe (F0 = F90 = 0): the mix falls back to tA, never 0 / 0.
        QCOMPARE(specularDominantMix(0.4, -0.3, 0.5, 0.1, 0.0, 0.0), 0.4);
        // Roughness 1: the lobe's centroid is N (cosine-like); a mirror: R.
        const glm::dvec2 rough = test::dominantMixAt(0.3, 1.0), mirror = test::dominantMixAt(0.3, 0.0);
        QVERIFY(rough.x > 0.97);
        QVERIFY(std::abs(mirror.x) < 1e-3);
    }

    // The lod between two mips: exact on each mip's roughness, increasing, continuous, and weighted
    // by alpha^2 between mips (roughness 0.1 of 6 mips reads mip 1 at 1/16, not 1/2).
    void prefilterLodBlendsByAlphaSquared()
    {
        const int levels = 6;
        for (int m = 0; m < levels; ++m)
            QCOMPARE(prefilterLod(double(m) / (levels - 1), levels), double(m));
        QCOMPARE(prefilterLod(0.1, levels), 0.0625);
        double previous = -1.0;
        for (int i = 0; i <= 1000; ++i) {
            const double lod = prefilterLod(i / 1000.0, levels);
            QVERIFY(lod > previous);
            QVERIFY(lod - previous < 0.03 || i == 0); // the steepest step is 4 (levels - 1) / 1000
            previous = lod;
        }
        QCOMPARE(prefilterLod(0.7, 1), 0.0); // one mip: always it
    }
};

QTEST_APPLESS_MAIN(SpecularDominantDirectionTest)
#include "test_specular_dominant_direction.moc"
