// How far the real-time anisotropic lights' energy compensation is off (docs/lobe-anisotropy.md): the
// lights multiply the stretched GGX by 1 + f0 (1 / Ess - 1) with Ess read from the isotropic BRDF LUT
// at the stand-in roughness (anisotropicLutRoughness); the exact compensation divides by the true
// lobe's own directional albedo E. For a white metal (f0 = 1) a light's reflection is then E / Ess
// times what its energy allows. Printed per roughness and strength (the largest and smallest over the
// view's elevation and azimuth), and bounded where it was measured.
#include "math/anisotropic_brdf.h"
#include "math/brdf_lut_reference.h"

#include <QTest>

#include <algorithm>
#include <cmath>

using namespace lookbench;
using namespace lookbench::brdf;

class AnisotropicCompensationErrorTest : public QObject {
    Q_OBJECT

    // E / Ess over the view directions with NdotV in `mus`, azimuths 0 (along T) to pi / 2 (along B).
    static std::pair<double, double> ratioRange(double r, double strength, std::initializer_list<double> mus)
    {
        double lo = 1e9, hi = -1e9;
        const AnisotropicAlphas a = anisotropicAlphas(r * r, strength);
        for (double mu : mus) {
            const glm::dvec2 lut = integrateBrdfLut(mu, anisotropicLutRoughness(r * r, strength), 1024);
            for (double phi : {0.0, 0.3927, 0.7854, 1.1781, 1.5708}) {
                const glm::dvec3 ve(std::sqrt(1.0 - mu * mu) * std::cos(phi), std::sqrt(1.0 - mu * mu) * std::sin(phi),
                                    mu);
                const double ratio = anisotropicSpecularAlbedo(ve, a.t, a.b, 4096) / (lut.x + lut.y);
                lo = std::min(lo, ratio);
                hi = std::max(hi, ratio);
            }
        }
        return {lo, hi};
    }

private slots:
    void lightsCompensationError()
    {
        double worstHi = -1e9, worstLo = 1e9, grazingHi = -1e9;
        for (double r : {0.1, 0.25, 0.5, 0.75, 1.0}) {
            QString row = QString("r %1:").arg(r, 4, 'f', 2);
            for (double s : {0.25, 0.5, 0.75, 1.0}) {
                const auto [lo, hi] = ratioRange(r, s, {0.2, 0.35, 0.5, 0.75, 1.0});
                const auto grazing = ratioRange(r, s, {0.05, 0.1});
                worstHi = std::max(worstHi, hi);
                worstLo = std::min(worstLo, lo);
                grazingHi = std::max(grazingHi, grazing.second);
                row += QString("  s %1 [%2, %3] (NdotV < 0.2: %4)")
                           .arg(s, 4, 'f', 2)
                           .arg(lo, 0, 'f', 3)
                           .arg(hi, 0, 'f', 3)
                           .arg(grazing.second, 0, 'f', 3);
            }
            qInfo("%s", qPrintable(row));
        }
        qInfo("white metal under a light, E / Ess over NdotV >= 0.2: [%.3f, %.3f]; NdotV 0.05..0.1 up to %.3f", worstLo,
              worstHi, grazingHi);
        // What docs/lobe-anisotropy.md states; a change of the stand-in or the LUT must update both.
        QVERIFY2(worstLo >= 0.78 && worstHi <= 1.38, qPrintable(QString("[%1, %2]").arg(worstLo).arg(worstHi)));
        QVERIFY(std::isfinite(grazingHi) && grazingHi < 3.0);
    }
};

QTEST_GUILESS_MAIN(AnisotropicCompensationErrorTest)
#include "test_anisotropic_compensation_error.moc"
