// The sun's shading approximation (math/sun_shading.h, GLSL twin shaders/pbr/sun_light.glsl) against
// the BRDF integrated over the disc: an orthographic sphere of normals seen along +z, lit by a disc
// of 0.5 or 3 degrees 50 degrees off the view, dielectric and metal, roughness 0.1 / 0.5 / 0.9. The
// RMS relative difference over the lit pixels (as the shaded-image measure of docs/hdri-sun.md) must
// stay within the bounds below; Karis's representative point as it is (the nearest point, alpha' =
// alpha + sin(r) / 2) and the plain point light are printed beside it (what the blend buys).
#include "math/sun_shading.h"

#include <QTest>

#include <cmath>

using namespace lookbench;
using namespace lookbench::sun;

namespace {

enum class Method { Disc, NearestPoint, Point };

double sphereRmsRelative(double roughness, bool metal, double radiusDegrees, Method method)
{
    const double radius = radiusDegrees * kPi / 180.0;
    const glm::dvec3 L = glm::normalize(glm::dvec3(std::sin(0.87), 0.3, std::cos(0.87)));
    constexpr int kSize = 48;
    double sum = 0.0;
    int count = 0;
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
            const double px = (x + 0.5) / kSize * 2.0 - 1.0, py = (y + 0.5) / kSize * 2.0 - 1.0;
            const double r2 = px * px + py * py;
            if (r2 >= 0.98)
                continue;
            SunSurface s;
            s.N = glm::dvec3(px, py, std::sqrt(1.0 - r2));
            s.V = glm::dvec3(0.0, 0.0, 1.0);
            s.perceptualRoughness = roughness;
            s.f0 = metal ? glm::dvec3(0.95, 0.64, 0.54) : glm::dvec3(0.04);
            s.diffuseColor = metal ? glm::dvec3(0.0) : glm::dvec3(0.5, 0.4, 0.3);
            if (glm::dot(s.N, L) < 0.05) // the terminator: where the ambient sky decides in an image
                continue;
            const glm::dvec3 exact = sunLightBrdfCosineReference(s, L, radius, roughness < 0.2 ? 96 : 32);
            glm::dvec3 approx;
            if (method == Method::Disc) {
                approx = sunLightBrdfCosine(s, L, radius);
            } else {
                glm::dvec3 specular, diffuse, unused;
                const glm::dvec3 R = glm::reflect(-s.V, s.N);
                const glm::dvec3 Ls =
                    method == Method::Point ? L : sunRepresentativeDirection(L, R, std::cos(radius), std::sin(radius));
                sunBrdfLobes(s, Ls, specular, unused);
                sunBrdfLobes(s, L, unused, diffuse);
                const double alpha = roughness * roughness, widened = std::min(alpha + 0.5 * std::sin(radius), 1.0);
                approx = specular * (method == Method::Point ? 1.0 : alpha * alpha / (widened * widened)) + diffuse;
            }
            // Relative to the pixel's luminance, with a floor of 2 % of the sun's diffuse white
            // (1 / pi): the sky fills the dark side of a real image.
            const double ref = 0.2126 * exact.r + 0.7152 * exact.g + 0.0722 * exact.b;
            const double got = 0.2126 * approx.r + 0.7152 * approx.g + 0.0722 * approx.b;
            const double rel = (got - ref) / std::max(ref, 0.02 * kInvPi);
            sum += rel * rel;
            ++count;
        }
    return std::sqrt(sum / std::max(count, 1));
}

// The highlight's energy: integral over the view hemisphere of f(v, disc) (N.l) (N.v), N = +z, the
// sun `incidence` off the normal, white metal; on a grid polar about the sun's mirror direction and
// dense near it (angle pi u^2, 64 steps of u, 24 of phi over the symmetric half).
double highlightEnergy(double roughness, double radius, double incidence, bool exact)
{
    SunSurface s;
    s.f0 = glm::dvec3(1.0);
    s.diffuseColor = glm::dvec3(0.0);
    s.perceptualRoughness = roughness;
    const glm::dvec3 L(std::sin(incidence), 0.0, std::cos(incidence)), M = glm::reflect(-L, s.N);
    const glm::dvec3 t = glm::normalize(glm::cross(glm::dvec3(0, 1, 0), M)), b = glm::cross(M, t);
    constexpr int kU = 64, kPhi = 24;
    double e = 0.0;
    for (int j = 0; j < kU; ++j) {
        const double u = (j + 0.5) / kU, theta = kPi * u * u, dTheta = 2.0 * kPi * u / kU;
        for (int i = 0; i < kPhi; ++i) {
            const double phi = kPi * (i + 0.5) / kPhi;
            s.V = M * std::cos(theta) + (t * std::cos(phi) + b * std::sin(phi)) * std::sin(theta);
            if (s.V.z <= 0.0)
                continue;
            const glm::dvec3 v =
                exact ? sunLightBrdfCosineReference(s, L, radius, 96) : sunLightBrdfCosine(s, L, radius);
            e += v.g * s.V.z * std::sin(theta) * dTheta * (kPi / kPhi);
        }
    }
    return e;
}

} // namespace

class TestSunShading : public QObject {
    Q_OBJECT
private slots:
    void representativePoint()
    {
        const glm::dvec3 L(0.0, 0.0, 1.0);
        const double r = 0.05;
        // Inside the disc: R itself. Outside: on the rim, in the plane of L and R.
        const glm::dvec3 inside = glm::normalize(glm::dvec3(0.01, 0.0, 1.0));
        QVERIFY(glm::length(sunRepresentativeDirection(L, inside, std::cos(r), std::sin(r)) - inside) < 1e-12);
        const glm::dvec3 outside = glm::normalize(glm::dvec3(1.0, 1.0, 1.0));
        const glm::dvec3 rim = sunRepresentativeDirection(L, outside, std::cos(r), std::sin(r));
        QVERIFY(std::abs(glm::dot(rim, L) - std::cos(r)) < 1e-12);
        QVERIFY(std::abs(rim.x - rim.y) < 1e-12 && rim.x > 0.0);
        // Opposite the sun: finite.
        const glm::dvec3 away = sunRepresentativeDirection(L, -L, std::cos(r), std::sin(r));
        QVERIFY(std::isfinite(away.x) && std::isfinite(away.z));
        // No disc: no spread, no renormalisation; a rough lobe keeps the centre.
        const double r3 = 3.0 * kPi / 180.0;
        QCOMPARE(sunSpecularSpread(0.25, 0.0, 0.0, 1.0), 0.0);
        QCOMPARE(sunSpecularNormalisation(0.25, 0.0, 0.0, 1.0), 1.0);
        QVERIFY(sunSpecularSpread(0.81, r3, std::sin(r3), 1.0) < 0.01);     // a wide lobe: the centre
        QVERIFY(sunSpecularSpread(0.01, r3, std::sin(r3), 1.0) > 0.6);      // a narrow one at the disc
        QVERIFY(sunSpecularSpread(0.01, r3, std::sin(r3), std::cos(0.3)) == 0.0); // its tail far away
        QVERIFY(std::isfinite(sunSpecularNormalisation(0.0, 0.0, 0.0, 1.0)));
        QVERIFY(std::isfinite(sunSpecularNormalisation(0.0, 0.05, 1.0, 0.0)));
        QVERIFY(std::isfinite(sunSpecularNormalisation(1e-6, 0.05, 0.5, 1e-6)));
    }

    // A sharp highlight under a wide disc keeps the disc's energy (Karis's alpha' = alpha + t sin(r) / 2
    // lost 25-38 % of it at roughness 0.1 under a 3-degree disc, and gained up to 70 % at grazing).
    void highlightKeepsTheDiscsEnergy()
    {
        const double radius = 3.0 * kPi / 180.0;
        for (double roughness : {0.1, 0.15, 0.3})
            for (double incidence : {0.0, 0.5, 1.0, 1.3}) {
                const double ratio = highlightEnergy(roughness, radius, incidence, false) /
                                     highlightEnergy(roughness, radius, incidence, true);
                qInfo("3 deg sun, roughness %.2f, %.0f deg off the normal: energy %.4f of the disc's", roughness,
                      incidence * 180.0 / kPi, ratio);
                QVERIFY(std::abs(ratio - 1.0) < 0.04);
            }
    }

    void sphereAgainstDisc()
    {
        // Bounds: measured values (printed) rounded up. The worst is a metal at roughness 0.1 under the
        // 3-degree disc (about 4 %): the highlight is the disc's image, soft-edged by the lobe, and one
        // point stands for it; the sky of a real image dilutes it (docs/hdri-sun.md).
        struct Case {
            double radius;
            double bound;
        };
        for (const Case c : {Case{0.5, 0.01}, Case{3.0, 0.03}})
            for (bool metal : {false, true})
                for (double roughness : {0.1, 0.5, 0.9}) {
                    const double disc = sphereRmsRelative(roughness, metal, c.radius, Method::Disc);
                    const double nearest = sphereRmsRelative(roughness, metal, c.radius, Method::NearestPoint);
                    const double point = sphereRmsRelative(roughness, metal, c.radius, Method::Point);
                    qInfo("%.1f deg sun, %s, roughness %.1f: RMS relative %.2f %% (nearest point %.2f %%, point "
                          "light %.2f %%)",
                          c.radius, metal ? "metal" : "dielectric", roughness, 100.0 * disc, 100.0 * nearest,
                          100.0 * point);
                    const bool hardest = metal && roughness < 0.2 && c.radius > 1.0;
                    QVERIFY(disc < (hardest ? 0.04 : c.bound));
                    if (hardest) // where a point light is furthest off, the disc is closer than either
                        QVERIFY(disc < point && disc < nearest);
                }
    }
};

QTEST_APPLESS_MAIN(TestSunShading)
#include "test_sun_shading.moc"
