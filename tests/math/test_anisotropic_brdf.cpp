// The anisotropic GGX lobe's CPU reference (renderer/math/anisotropic_brdf.h, docs/lobe-anisotropy.md):
// glTF's roughness pair, the distribution's normalisation, the reduction to the isotropic lobe at
// strength 0, the visible-normal sampler against a brute-force integral, the anisotropy frame's
// degenerate cases, and the white furnace of the whole surface for strength and roughness 0..1.
#include "math/anisotropic_brdf.h"
#include "math/brdf.h"
#include "math/brdf_lut_reference.h"
#include "math/constants.h"

#include <QTest>

#include <algorithm>
#include <cmath>
#include <limits>

using namespace lookbench;
using namespace lookbench::brdf;

namespace {

glm::dvec3 spherical(double theta, double phi)
{
    return {std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)};
}

// Integral of f(direction) over the upper hemisphere, midpoint rule on an n x 4n (theta, phi) grid.
template <typename F>
double hemisphereIntegral(int n, F&& f)
{
    double sum = 0.0;
    const double dt = 0.5 * kPi / n, dp = 2.0 * kPi / (4 * n);
    for (int i = 0; i < n; ++i) {
        const double theta = (i + 0.5) * dt;
        for (int j = 0; j < 4 * n; ++j)
            sum += f(spherical(theta, (j + 0.5) * dp)) * std::sin(theta) * dt * dp;
    }
    return sum;
}

bool finite(const glm::dvec3& v)
{
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

} // namespace

class AnisotropicBrdfTest : public QObject {
    Q_OBJECT
private slots:
    void alphasFollowGltf()
    {
        // alpha_t = mix(alpha, 1, strength^2), alpha_b = alpha.
        const AnisotropicAlphas a = anisotropicAlphas(0.25, 0.5);
        QCOMPARE(a.t, 0.25 + 0.75 * 0.25);
        QCOMPARE(a.b, 0.25);
        QCOMPARE(anisotropicAlphas(0.01, 1.0).t, 1.0);
        QCOMPARE(anisotropicAlphas(0.3, 0.0).t, 0.3);
        QCOMPARE(anisotropicAlphas(1.0, 0.7).t, 1.0); // roughness 1 cannot stretch further
    }

    // Integral of D (N.H) over half vectors = 1, for round and stretched lobes (1e-3 of a 512 x 2048 grid).
    void distributionIsNormalised()
    {
        for (const auto& [at, ab] : {std::pair{0.3, 0.3}, {0.6, 0.2}, {1.0, 0.1}, {0.9, 0.5}}) {
            const double integral = hemisphereIntegral(
                512, [&](const glm::dvec3& h) { return distributionGgxAnisotropic(h.z, h.x, h.y, at, ab) * h.z; });
            qInfo("integral of D cos for (%.2f, %.2f): %.5f", at, ab, integral);
            QVERIFY2(std::abs(integral - 1.0) < 1e-3, qPrintable(QString::number(integral)));
        }
    }

    // At strength 0 the lobe is the isotropic GGX with the height-correlated Smith.
    void strengthZeroIsIsotropic()
    {
        const double alpha = 0.2;
        for (double thetaH : {0.0, 0.3, 0.9})
            for (double phi : {0.0, 1.1, 2.5}) {
                const glm::dvec3 h = spherical(thetaH, phi);
                QVERIFY(std::abs(distributionGgxAnisotropic(h.z, h.x, h.y, alpha, alpha) -
                                 distributionGgx(h.z, alpha)) < 1e-9 * distributionGgx(h.z, alpha));
            }
        const glm::dvec3 v = spherical(0.8, 0.4), l = spherical(1.2, 2.9);
        const auto lambdaTerm = [&](double c) { return std::sqrt(c * c * (1.0 - alpha * alpha) + alpha * alpha); };
        const double isotropic = 0.5 / (l.z * lambdaTerm(v.z) + v.z * lambdaTerm(l.z));
        QVERIFY(std::abs(visibilityGgxAnisotropic(l.z, v.z, v.x, v.y, l.x, l.y, alpha, alpha) - isotropic) < 1e-12);
        QVERIFY(std::abs(smithG1GgxAnisotropic(v.z, v.x, v.y, alpha, alpha) - smithG1Ggx(v.z, alpha)) < 1e-12);
    }

    // The visible-normal sampler (weights G2 / G1) against a brute-force grid of D V NdotL: the two
    // estimate the same directional albedo when sampler and pdf are right (tolerance 5e-3).
    void samplerMatchesBruteForce()
    {
        for (const auto& [at, ab, thetaV, phiV] :
             {std::tuple{0.6, 0.2, 1.0, 0.5}, {1.0, 0.15, 0.4, 2.0}, {0.35, 0.35, 1.3, 0.0}}) {
            const glm::dvec3 v = spherical(thetaV, phiV);
            const double sampled = anisotropicSpecularAlbedo(v, at, ab, 1u << 16);
            const double grid = hemisphereIntegral(1024, [&](const glm::dvec3& l) {
                const glm::dvec3 h = glm::normalize(l + v);
                return distributionGgxAnisotropic(h.z, h.x, h.y, at, ab) *
                       visibilityGgxAnisotropic(l.z, v.z, v.x, v.y, l.x, l.y, at, ab) * l.z;
            });
            qInfo("albedo at (%.2f, %.2f), view (%.1f, %.1f): sampled %.5f, grid %.5f", at, ab, thetaV, phiV, sampled,
                  grid);
            QVERIFY2(std::abs(sampled - grid) < 5e-3, qPrintable(QString("%1 vs %2").arg(sampled).arg(grid)));
        }
    }

    // The frame: rotation and texture direction turn T counter-clockwise toward B; degenerate input
    // (a zero direction, a tangent along N, NaN) still gives a finite orthonormal frame.
    void frameIsFiniteAndOrthonormal()
    {
        const glm::dvec3 N(0, 0, 1), T(1, 0, 0), B(0, 1, 0);
        const AnisotropicFrame quarter = anisotropicFrame(N, T, B, 0.5 * kPi);
        QVERIFY(glm::length(quarter.T - B) < 1e-12);
        const AnisotropicFrame mapped = anisotropicFrame(N, T, B, 0.0, glm::dvec2(0.0, -2.0));
        QVERIFY(glm::length(mapped.T + B) < 1e-12);
        const double nan = std::numeric_limits<double>::quiet_NaN();
        for (const auto& [tangent, direction] :
             {std::pair{N, glm::dvec2(1, 0)}, {glm::dvec3(0.0), glm::dvec2(1, 0)}, {T, glm::dvec2(0, 0)},
              {glm::dvec3(nan), glm::dvec2(1, 0)}, {T, glm::dvec2(nan, 0)}}) {
            const AnisotropicFrame f = anisotropicFrame(N, tangent, glm::cross(N, tangent), 0.3, direction);
            QVERIFY(finite(f.T) && finite(f.B));
            QVERIFY(std::abs(glm::length(f.T) - 1.0) < 1e-9 && std::abs(glm::dot(f.T, N)) < 1e-9);
            QVERIFY(std::abs(glm::dot(f.B, f.T)) < 1e-9);
            AnisotropicSurface s;
            s.strength = 1.0;
            s.frame = f;
            s.base.perceptualRoughness = 0.03;
            s.base.f0 = glm::dvec3(1.0);
            QVERIFY(finite(anisotropicPunctualBrdfCosine(s, glm::normalize(glm::dvec3(0.3, 0.1, 1)), N)));
            QVERIFY(finite(anisotropicBentNormal(f, N, 1.0, 0.03)));
        }
    }

    // The bent normal is N where nothing is stretched (strength 0, or roughness 1) and leaves N in the
    // plane of N and the view's component across B as the lobe stretches.
    void bentNormalLimits()
    {
        const AnisotropicFrame f;
        const glm::dvec3 V = glm::normalize(glm::dvec3(0.3, 0.5, 0.8));
        QVERIFY(glm::length(anisotropicBentNormal(f, V, 0.0, 0.3) - f.N) < 1e-12);
        QVERIFY(glm::length(anisotropicBentNormal(f, V, 1.0, 1.0) - f.N) < 1e-12);
        const glm::dvec3 bent = anisotropicBentNormal(f, V, 1.0, 0.0);
        QVERIFY(std::abs(glm::dot(bent, f.B)) < 1e-12); // in the plane perpendicular to B
    }

    // White furnace of the surface the reference mode integrates: the true lobe with the compensation
    // of its own albedo (E from 4096 visible normals, the furnace from another 3001) on a white metal,
    // for every strength, roughness and view: [0.8, 1 + 1e-2] (1e-2: the two quadratures' difference,
    // measured below 3e-3). A white dielectric is held to its isotropic self (strength 0): the
    // reference BRDF's Lambert term is not coupled to the specular albedo, so at grazing both exceed 1
    // (up to 1.72 at roughness 0.03, NdotV 0.05); the anisotropy adds at most 2e-2 to that (measured
    // 9.9e-3: its compensation grows as the stretched lobe's albedo falls).
    // Also printed: the metal's albedo with the real-time compensation (the isotropic LUT at
    // anisotropicLutRoughness), which the lights see (docs/lobe-anisotropy.md).
    void whiteFurnace()
    {
        double lo = 1e9, hi = -1e9, rtLo = 1e9, rtHi = -1e9, excess = -1e9;
        for (double metallic : {0.0, 1.0})
            for (double r : {0.03, 0.25, 0.5, 0.75, 1.0})
                for (double mu : {0.05, 0.2, 0.5, 0.8, 1.0})
                    for (double phi : {0.0, 0.7, 1.5}) {
                        const glm::dvec3 ve(std::sqrt(1.0 - mu * mu) * std::cos(phi),
                                            std::sqrt(1.0 - mu * mu) * std::sin(phi), mu);
                        double isotropic = 0.0;
                        for (double strength : {0.0, 0.25, 0.5, 0.75, 1.0}) {
                            const AnisotropicAlphas a = anisotropicAlphas(r * r, strength);
                            AnisotropicSurface s;
                            s.strength = strength;
                            s.base.perceptualRoughness = r;
                            s.base.f0 = metallic > 0 ? glm::dvec3(1.0) : glm::dvec3(0.04);
                            s.base.diffuseColor = glm::dvec3(1.0 - metallic);
                            const double E = anisotropicSpecularAlbedo(ve, a.t, a.b, 4096);
                            QVERIFY2(E > 0.0 && E <= 1.0 + 1e-9, qPrintable(QString::number(E)));
                            s.base.specularCompensation = glm::dvec3(1.0) + s.base.f0 * (1.0 / E - 1.0);
                            const double albedo = anisotropicFurnaceAlbedo(s, ve, 3001).x;
                            if (metallic > 0) {
                                lo = std::min(lo, albedo);
                                hi = std::max(hi, albedo);
                            } else if (strength == 0.0) {
                                isotropic = albedo;
                            } else {
                                excess = std::max(excess, albedo - isotropic);
                            }
                            if (metallic > 0 && mu >= 0.2 && strength > 0) {
                                const glm::dvec2 lut =
                                    integrateBrdfLut(mu, anisotropicLutRoughness(r * r, strength), 1024);
                                rtLo = std::min(rtLo, E / (lut.x + lut.y));
                                rtHi = std::max(rtHi, E / (lut.x + lut.y));
                            }
                        }
                    }
        qInfo("anisotropic white furnace, metal (true lobe, its own compensation): [%.4f, %.4f]", lo, hi);
        qInfo("dielectric: largest excess over the isotropic surface %+.4f", excess);
        qInfo("white metal with the real-time compensation, NdotV >= 0.2: [%.3f, %.3f]", rtLo, rtHi);
        QVERIFY2(lo >= 0.8 && hi <= 1.01, qPrintable(QString("[%1, %2]").arg(lo).arg(hi)));
        QVERIFY2(excess <= 2e-2, qPrintable(QString::number(excess)));
        // The real-time lights' compensation is an approximation: bounded where it was measured.
        QVERIFY2(rtLo >= 0.75 && rtHi <= 1.4, qPrintable(QString("[%1, %2]").arg(rtLo).arg(rtHi)));
    }
};

QTEST_GUILESS_MAIN(AnisotropicBrdfTest)
#include "test_anisotropic_brdf.moc"
