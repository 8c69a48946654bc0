// The thin-film Fresnel's CPU reference (renderer/math/iridescence.h, docs/lobe-iridescence.md) and the
// real-time lobe's CPU twin (math/iridescent_lobe.h): the Airy sum against a brute-force spectral
// integral of the closed-form Airy reflectance, the reduction to the base at zero thickness and at a
// film of the outside's IOR, energy (every channel within [0, 1] up to the sensitivity fit), finite
// output at the extremes, a visible hue change with thickness, and the split-sum weights' furnace.
#include "math/constants.h"
#include "math/iridescence.h"
#include "math/iridescent_lobe.h"

#include <QTest>

#include <algorithm>
#include <cmath>

using namespace lookbench;
using namespace lookbench::brdf;

namespace {

double schlick(double f0, double c)
{
    return f0 + (1.0 - f0) * std::pow(1.0 - c, 5.0);
}

bool finite(const glm::dvec3& v)
{
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// The same film integrated over wavenumber nu (1/m) instead of summed in Fourier space: the Airy
// reflectance of the internal bounces, R(nu) = C0 + (Rs - T121) sum_m 2 r^m cos(m d), d = 2 pi nu OPD + phi,
// r = sqrt(R12 R23), over its first `harmonics` terms or (harmonics 0) all of them in closed form,
// (Rs - T121) 2 (r cos d - r^2) / (1 - 2 r cos d + r^2), weighted by the Gaussian sensitivities whose
// Fourier transforms evalSensitivity() evaluates (g(nu) = a / sqrt(2) exp(-(nu - mu)^2 / (4 var)) has
// transform a sqrt(2 pi var) cos(2 pi mu x + s) exp(-(2 pi x)^2 var)), then XYZ -> Rec.709. The mean C0
// is added as it is (achromatic: the method's DC term). Clamped to [0, 1] as evalIridescence is.
glm::dvec3 spectralIridescence(double filmIor, double cosTheta1, double thicknessNm, double baseF0, int harmonics)
{
    const double fade = std::clamp(thicknessNm / kIridescenceFadeThickness, 0.0, 1.0);
    const double eta2 = 1.0 + (filmIor - 1.0) * fade * fade * (3.0 - 2.0 * fade);
    const double cosTheta2 = std::sqrt(1.0 - (1.0 - cosTheta1 * cosTheta1) / (eta2 * eta2));
    const double r0 = (eta2 - 1.0) / (eta2 + 1.0);
    const double r12 = schlick(r0 * r0, cosTheta1), t121 = 1.0 - r12;
    const double s = std::sqrt(std::min(baseF0, 0.9999)), baseIor = (1.0 + s) / (1.0 - s);
    const double r1 = (baseIor - eta2) / (baseIor + eta2);
    const double r23 = schlick(r1 * r1, cosTheta2);
    const double phi = (eta2 < 1.0 ? 0.0 : kPi) + (baseIor < eta2 ? kPi : 0.0);
    const double r123 = std::clamp(r12 * r23, 1e-5, 0.9999), r = std::sqrt(r123);
    const double rs = t121 * t121 * r23 / (1.0 - r123);
    const double opd = 2.0 * eta2 * thicknessNm * cosTheta2 * 1e-9; // metres
    const double amplitude[4] = {5.4856e-13, 4.4201e-13, 5.2481e-13, 9.7470e-14};
    const double mean[4] = {1.6810e+06, 1.7953e+06, 2.2084e+06, 2.2399e+06};
    const double variance[4] = {4.3278e+09, 9.3046e+09, 6.6121e+09, 4.5282e+09};
    glm::dvec3 xyz(0.0);
    const double dnu = 200.0;
    for (double nu = 0.5 * dnu; nu < 4.0e6; nu += dnu) {
        const double d = kTwoPi * nu * opd + phi, c = std::cos(d);
        double series = 0.0;
        if (harmonics == 0)
            series = 2.0 * (r * c - r * r) / (1.0 - 2.0 * r * c + r * r);
        for (int m = 1; m <= harmonics; ++m)
            series += 2.0 * std::pow(r, m) * std::cos(m * d);
        const double oscillation = (rs - t121) * series;
        for (int k = 0; k < 4; ++k) {
            const double g = amplitude[k] / std::sqrt(2.0) * std::exp(-(nu - mean[k]) * (nu - mean[k]) / (4.0 * variance[k]));
            xyz[k == 3 ? 0 : k] += g * oscillation * dnu;
        }
    }
    xyz /= 1.0685e-7;
    const glm::dvec3 rgb = glm::dvec3(r12 + rs) + glm::dvec3(3.2404542 * xyz.x - 1.5371385 * xyz.y - 0.4985314 * xyz.z,
                                                             -0.9692660 * xyz.x + 1.8760108 * xyz.y + 0.0415560 * xyz.z,
                                                             0.0556434 * xyz.x - 0.2040259 * xyz.y + 1.0572252 * xyz.z);
    return glm::clamp(rgb, 0.0, 1.0);
}

} // namespace

class IridescenceTest : public QObject {
    Q_OBJECT
private slots:
    // The Fourier sum equals the spectral integral of the same two harmonics (the closed-form algebra,
    // phases and sensitivities: 1e-6, 5e-15 measured), and against the whole Airy series it is off by what the two
    // harmonics leave out, (R12 R23)^(3/2) and up: 1e-3 over a dielectric base (F0 0.04), up to 0.05 over
    // a bright metal-like base (F0 0.9) seen at 75 degrees, where R12 R23 reaches 0.2. Films of
    // 50..1000 nm, IOR 1.3 and 1.8, head on and at 75 degrees.
    void fourierSumMatchesSpectralIntegral()
    {
        double twoHarmonics = 0.0, dielectric = 0.0, metal = 0.0;
        for (double ior : {1.3, 1.8})
            for (double f0 : {0.04, 0.9})
                for (double c : {1.0, 0.26})
                    for (double d : {50.0, 150.0, 300.0, 550.0, 1000.0}) {
                        const glm::dvec3 sum = evalIridescence(1.0, ior, c, d, glm::dvec3(f0));
                        const glm::dvec3 truncated = spectralIridescence(ior, c, d, f0, 2);
                        const glm::dvec3 full = spectralIridescence(ior, c, d, f0, 0);
                        for (int k = 0; k < 3; ++k) {
                            twoHarmonics = std::max(twoHarmonics, std::abs(sum[k] - truncated[k]));
                            double& worst = f0 < 0.5 ? dielectric : metal;
                            worst = std::max(worst, std::abs(sum[k] - full[k]));
                        }
                    }
        qInfo("thin film: worst |Fourier sum - spectral integral| of two harmonics %.2e; of the whole Airy series "
              "%.2e over F0 0.04, %.2e over F0 0.9",
              twoHarmonics, dielectric, metal);
        QVERIFY2(twoHarmonics < 1e-6, qPrintable(QString::number(twoHarmonics)));
        QVERIFY2(dielectric < 1e-3, qPrintable(QString::number(dielectric)));
        QVERIFY2(metal < 0.05, qPrintable(QString::number(metal)));
    }

    // No film. At zero thickness the film's IOR is the outside's: head on, the base's Schlick Fresnel is
    // what is left (to the 0.008 the clamped R12 R23 >= 1e-5 leaves of the harmonics); toward grazing
    // Schlick's R12 of F0 = 0 still rises as (1 - cos)^5 (0.17 at cos 0.3), which is why the lobe gives
    // a film of zero thickness no weight at all (as the Sample Viewer does): measured here, so the rule
    // is known to be needed.
    void noFilmIsTheBase()
    {
        double headOn = 0.0, grazing = 0.0;
        for (double f0 : {0.02, 0.04, 0.2, 0.6, 0.95}) {
            for (double c : {1.0, 0.9}) {
                const glm::dvec3 got = evalIridescence(1.0, 1.3, c, 0.0, glm::dvec3(f0));
                for (int k = 0; k < 3; ++k)
                    headOn = std::max(headOn, std::abs(got[k] - schlick(f0, c)));
            }
            const glm::dvec3 at = evalIridescence(1.0, 1.3, 0.3, 0.0, glm::dvec3(f0));
            grazing = std::max(grazing, std::abs(at.g - schlick(f0, 0.3)));
        }
        qInfo("no film: worst |F - Schlick| %.2e head on (cos >= 0.9), %.3f at cos 0.3", headOn, grazing);
        QVERIFY2(headOn < 8e-3, qPrintable(QString::number(headOn)));
        QVERIFY(grazing > 0.1);
        QCOMPARE(iridescenceWeight(1.0, 0.0), 0.0);
        QCOMPARE(iridescenceWeight(0.7, 250.0), 0.7);
        QCOMPARE(iridescenceWeight(1.5, 250.0), 1.0);
    }

    // A reflectance: every channel in [0, 1] (saturated films reach 1.15 in Rec.709's red before the
    // clamp) over thickness, angle, IOR and base; and finite at the extremes: cos 0 and 1, thickness 0 and 1e5 nm, film IOR 1 and 4 (below the base
    // and above it: both phase cases), F0 0 and 1 (a perfect mirror), TIR of a film thinner than air.
    void boundedAndFinite()
    {
        double lo = 1e9, hi = -1e9;
        for (double ior : {1.0, 1.2, 1.5, 2.5, 4.0})
            for (double f0 : {0.0, 0.04, 0.3, 0.9, 1.0})
                for (double c : {0.0, 1e-4, 0.1, 0.5, 0.9, 1.0})
                    for (double d : {0.0, 1.0, 30.0, 120.0, 250.0, 400.0, 800.0, 1200.0, 1e5}) {
                        const glm::dvec3 f = evalIridescence(1.0, ior, c, d, glm::dvec3(f0));
                        QVERIFY(finite(f));
                        lo = std::min({lo, f.x, f.y, f.z});
                        hi = std::max({hi, f.x, f.y, f.z});
                    }
        qInfo("thin film over the grid: min %.4f max %.4f", lo, hi);
        QVERIFY(lo >= 0.0);
        QVERIFY2(hi <= 1.0, qPrintable(QString::number(hi)));
        // A film rarer than the outside medium reflects all beyond its critical angle.
        QCOMPARE(evalIridescence(1.5, 1.0, 0.1, 300.0, glm::dvec3(0.04)), glm::dvec3(1.0));
        // A perfect mirror stays one.
        const glm::dvec3 mirror = evalIridescence(1.0, 1.3, 0.6, 300.0, glm::dvec3(1.0));
        QVERIFY2(std::abs(mirror.g - 1.0) < 2e-3, qPrintable(QString::number(mirror.g)));
    }

    // The film colours the reflection, and its colour moves with the thickness: over a dielectric the
    // head-on Fresnel at 250 nm and 400 nm differ in hue (channel ratios) by far more than the plain
    // base (grey) would allow; very thick films average to the incoherent C0 (grey again).
    void hueMovesWithThickness()
    {
        const auto chroma = [](const glm::dvec3& f) {
            const double m = std::max({f.x, f.y, f.z});
            return (m - std::min({f.x, f.y, f.z})) / m;
        };
        const glm::dvec3 a = evalIridescence(1.0, 1.3, 1.0, 250.0, glm::dvec3(0.04));
        const glm::dvec3 b = evalIridescence(1.0, 1.3, 1.0, 400.0, glm::dvec3(0.04));
        const glm::dvec3 thick = evalIridescence(1.0, 1.3, 1.0, 1e5, glm::dvec3(0.04));
        qInfo("head on, F0 0.04 under IOR 1.3: 250 nm (%.4f %.4f %.4f), 400 nm (%.4f %.4f %.4f), 1e5 nm (%.4f %.4f %.4f)",
              a.x, a.y, a.z, b.x, b.y, b.z, thick.x, thick.y, thick.z);
        QVERIFY(chroma(a) > 0.2 && chroma(b) > 0.2);
        QVERIFY(std::abs(a.x / a.z - b.x / b.z) > 0.2);
        QVERIFY2(chroma(thick) < 1e-3, qPrintable(QString::number(chroma(thick))));
    }

    // Inverting Schlick gives back the F0 it was made from, with a free F90 (KHR_materials_specular
    // scales it below 1), at every angle short of grazing.
    void schlickInversionTakesF90()
    {
        for (double f90 : {1.0, 0.5, 0.1})
            for (double c : {1.0, 0.7, 0.3, 0.05}) {
                const glm::dvec3 f0(0.04, 0.3, 0.9), F90(f90);
                const double x5 = std::pow(1.0 - c, 5.0);
                const glm::dvec3 f = f0 + (F90 - f0) * x5;
                const glm::dvec3 back = schlickToF0(f, F90, c);
                QVERIFY2(glm::all(glm::lessThan(glm::abs(back - f0), glm::dvec3(1e-12))),
                         qPrintable(QString("f90 %1 cos %2").arg(f90).arg(c)));
            }
    }

    // The split-sum weights with the film keep the white furnace: a white dielectric (diffuse 1)
    // reflects FssEss + FmsEms and diffuses the rest, exactly 1; a white metal's film reflects ~1
    // (F0 = 1 mirrors whatever the film does), so Ess + Ems = 1, less where the F0 that inverting
    // Schlick recovers from the film falls a little under 1 (measured min 0.98998). Over roughness,
    // NdotV and thickness.
    void splitSumFurnace()
    {
        double lo = 1e9, hi = -1e9;
        for (double metal : {0.0, 1.0})
            for (double r : {0.03, 0.5, 1.0})
                for (double c : {0.02, 0.3, 1.0})
                    for (double d : {100.0, 250.0, 400.0, 800.0}) {
                        IridescentSurface s;
                        s.f0 = glm::mix(glm::dvec3(0.04), glm::dvec3(1.0), metal);
                        s.diffuseColor = glm::dvec3(1.0 - metal);
                        s.perceptualRoughness = r;
                        s.factor = 1.0;
                        s.thicknessNm = d;
                        const glm::dvec2 lut(0.6 - 0.3 * r, 0.05 + 0.1 * r); // any plausible (A, B)
                        const SplitSumWeights w = iridescentSplitSumWeights(s, c, lut, true);
                        const glm::dvec3 albedo = w.specular + w.multiScatter + w.dielectric * s.diffuseColor;
                        for (int k = 0; k < 3; ++k) {
                            lo = std::min(lo, albedo[k]);
                            hi = std::max(hi, albedo[k]);
                        }
                    }
        qInfo("split-sum furnace with the film: min %.5f max %.5f", lo, hi);
        QVERIFY(lo > 0.985);
        QVERIFY(hi < 1.005);
    }
};

QTEST_GUILESS_MAIN(IridescenceTest)
#include "test_iridescence.moc"
