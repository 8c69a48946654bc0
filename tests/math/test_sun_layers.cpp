// The split sun on the layered lobes (math/sun_layers.h, GLSL twin shaders/pbr/sun_layers.glsl):
// a coated and a sheen material under a disc of 0.5 or 3 degrees, the whole stack as the real-time
// frame composes it against the layered BRDF averaged over the disc. On an orthographic sphere of
// normals (the RMS relative difference over the lit pixels, as test_sun_shading), and as energy: the
// stack's light integrated over the hemisphere of view directions, which the split must neither lose
// nor make up. Beside each, the stack with its layers dark (before they saw the split sun).
#include "math/sun_layers.h"

#include <QTest>

#include <cmath>

using namespace lookbench;
using namespace lookbench::sun;

namespace {

const glm::dvec3 kSun = glm::normalize(glm::dvec3(std::sin(0.87), 0.3, std::cos(0.87)));

enum class Lobe { Coat, Sheen };

brdf::LayeredSurface layeredSurface(Lobe lobe, double roughness)
{
    brdf::LayeredSurface s;
    s.base.perceptualRoughness = 0.5;
    if (lobe == Lobe::Coat) {
        s.base.diffuseColor = glm::dvec3(0.5, 0.1, 0.05); // a red paint under a clear coat
        s.clearcoat = 1.0;
        s.clearcoatRoughness = roughness;
    } else {
        s.base.diffuseColor = glm::dvec3(0.1, 0.1, 0.3); // a dark velvet with a white sheen
        s.sheenColor = glm::dvec3(1.0);
        s.sheenRoughness = roughness;
    }
    return s;
}

double luminance(const glm::dvec3& c)
{
    return 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b;
}

struct Albedos {
    double sheen = 0.0, coat = 0.0;
};

Albedos albedos(const brdf::LayeredSurface& s, double NdotV)
{
    Albedos a;
    if (s.sheenColor.r > 0.0)
        a.sheen = brdf::integrateSheenAlbedo(NdotV, s.sheenRoughness, 32);
    if (s.clearcoat > 0.0)
        a.coat = brdf::clearcoatAlbedo(NdotV, s.clearcoatRoughness, 128);
    return a;
}

int discSamples(double roughness)
{
    return roughness < 0.2 ? 64 : 16;
}

struct Result {
    double rms = 0.0, rmsDark = 0.0;
};

// The sphere of normals seen along +z (N = Nc), lit pixels only; relative with a floor of 2 % of the
// sun's diffuse white (1 / pi), as test_sun_shading.
Result sphereRmsRelative(Lobe lobe, double roughness, double radiusDegrees)
{
    const double radius = radiusDegrees * kPi / 180.0;
    const brdf::LayeredSurface s = layeredSurface(lobe, roughness);
    constexpr int kSize = 40;
    double sum = 0.0, sumDark = 0.0;
    int count = 0;
    const glm::dvec3 V(0.0, 0.0, 1.0);
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
            const double px = (x + 0.5) / kSize * 2.0 - 1.0, py = (y + 0.5) / kSize * 2.0 - 1.0;
            const double r2 = px * px + py * py;
            if (r2 >= 0.98)
                continue;
            const glm::dvec3 N(px, py, std::sqrt(1.0 - r2));
            if (glm::dot(N, kSun) < 0.05)
                continue;
            const Albedos a = albedos(s, N.z);
            const double exact = luminance(
                sunLayeredBrdfCosineReference(s, a.sheen, a.coat, N, N, V, kSun, radius, discSamples(roughness)));
            const double floor = std::max(exact, 0.02 * kInvPi);
            const double got = luminance(sunLayeredBrdfCosine(s, a.sheen, a.coat, N, N, V, kSun, radius));
            const double dark = luminance(sunLayeredBrdfCosine(s, a.sheen, a.coat, N, N, V, kSun, radius, false));
            sum += std::pow((got - exact) / floor, 2.0);
            sumDark += std::pow((dark - exact) / floor, 2.0);
            ++count;
        }
    return {std::sqrt(sum / std::max(count, 1)), std::sqrt(sumDark / std::max(count, 1))};
}

struct Energy {
    double exact = 0.0, split = 0.0, dark = 0.0; // hemispherical integral over V of the stack's light
};

// N = Nc = +z, the sun 45 degrees up: integral of f(v, sun) (N.l) (N.v) dv over the view hemisphere,
// per unit irradiance. A narrow lobe is a peak in v about the sun's mirror direction M, so the grid is
// polar about M and dense near it: angle theta = pi u^2 from M (48 steps of u), 48 of phi.
Energy hemisphereEnergy(Lobe lobe, double roughness, double radiusDegrees)
{
    const double radius = radiusDegrees * kPi / 180.0;
    const brdf::LayeredSurface s = layeredSurface(lobe, roughness);
    const glm::dvec3 N(0.0, 0.0, 1.0), L = glm::normalize(glm::dvec3(1.0, 0.0, 1.0));
    const glm::dvec3 M = glm::reflect(-L, N), t = glm::normalize(glm::cross(glm::dvec3(0, 1, 0), M)),
                     b = glm::cross(M, t);
    constexpr int kU = 48, kPhi = 48;
    Energy e;
    for (int j = 0; j < kU; ++j) {
        const double u = (j + 0.5) / kU, theta = kPi * u * u;
        const double dTheta = kPi * 2.0 * u / kU; // d(theta) = 2 pi u du
        for (int i = 0; i < kPhi; ++i) {
            const double phi = kTwoPi * (i + 0.5) / kPhi;
            const glm::dvec3 V = M * std::cos(theta) + (t * std::cos(phi) + b * std::sin(phi)) * std::sin(theta);
            if (V.z <= 0.0)
                continue;
            const Albedos a = albedos(s, V.z);
            const double weight = V.z * std::sin(theta) * dTheta * (kTwoPi / kPhi); // (N.v) dv
            e.exact += weight * luminance(sunLayeredBrdfCosineReference(s, a.sheen, a.coat, N, N, V, L, radius,
                                                                        discSamples(roughness)));
            e.split += weight * luminance(sunLayeredBrdfCosine(s, a.sheen, a.coat, N, N, V, L, radius));
            e.dark += weight * luminance(sunLayeredBrdfCosine(s, a.sheen, a.coat, N, N, V, L, radius, false));
        }
    }
    return e;
}

} // namespace

class TestSunLayers : public QObject {
    Q_OBJECT
  private slots:
    void finiteAtTheExtremes()
    {
        const glm::dvec3 N(0.0, 0.0, 1.0);
        for (double r : {0.0, 0.03, 1.0})
            for (const glm::dvec3& V : {N, glm::normalize(glm::dvec3(1.0, 0.0, 1e-6))})
                for (const glm::dvec3& L : {N, -N, glm::normalize(glm::dvec3(1.0, 0.0, 1e-6)), V}) {
                    QVERIFY(std::isfinite(sunClearcoatBrdfCosine(std::max(r, 0.03), N, V, L, 0.0)));
                    QVERIFY(std::isfinite(sunClearcoatBrdfCosine(std::max(r, 0.03), N, V, L, 0.14)));
                    QVERIFY(std::isfinite(sunSheenBrdfCosine(r, N, V, L)));
                }
        // Below the coat's horizon nothing.
        QCOMPARE(sunClearcoatBrdfCosine(0.5, N, N, -N, 0.05), 0.0);
        QCOMPARE(sunSheenBrdfCosine(0.5, N, N, -N), 0.0);
    }

    void sphereAgainstDisc()
    {
        // Bounds: the measured values (printed) rounded up; the dark layers are printed to show what
        // lighting them buys, and must be far worse.
        for (Lobe lobe : {Lobe::Coat, Lobe::Sheen})
            for (double radius : {0.5, 3.0})
                for (double roughness : {0.1, 0.5, 0.9}) {
                    const Result r = sphereRmsRelative(lobe, roughness, radius);
                    qInfo("%s, %.1f deg sun, roughness %.1f: RMS relative %.2f %% (layers dark: %.2f %%)",
                          lobe == Lobe::Coat ? "coat" : "sheen", radius, roughness, 100.0 * r.rms, 100.0 * r.rmsDark);
                    QVERIFY(std::isfinite(r.rms));
                    const double bound = lobe == Lobe::Coat && roughness < 0.2 && radius > 1.0 ? 0.03 : 0.01;
                    QVERIFY(r.rms < bound);
                    QVERIFY(r.rmsDark > 1.5 * r.rms);
                }
    }

    void energyOfTheSplit()
    {
        // What the disc gives the stack, integrated over the view hemisphere: the split's sun gives the
        // same (the remaining environment lost exactly E, removeSun), to the percent below.
        for (Lobe lobe : {Lobe::Coat, Lobe::Sheen})
            for (double radius : {0.5, 3.0})
                for (double roughness : {0.1, 0.5, 0.9}) {
                    const Energy e = hemisphereEnergy(lobe, roughness, radius);
                    qInfo("%s, %.1f deg sun, roughness %.1f: reflected %.4f of E (split %.4f, %+.2f %%; layers dark "
                          "%.4f, %+.1f %%)",
                          lobe == Lobe::Coat ? "coat" : "sheen", radius, roughness, e.exact, e.split,
                          100.0 * (e.split / e.exact - 1.0), e.dark, 100.0 * (e.dark / e.exact - 1.0));
                    QVERIFY(e.exact > 0.0 && e.exact < 1.0);
                    QVERIFY(std::abs(e.split / e.exact - 1.0) < 0.01);
                    // A sheen of roughness 0.1 reflects toward grazing views, which weigh little here (N.v):
                    // its share is under 1 % of this integral (13 % RMS of the sphere's pixels, above).
                    if (lobe == Lobe::Coat || roughness >= 0.5)
                        QVERIFY(e.dark < 0.97 * e.exact);
                }
    }
};

QTEST_APPLESS_MAIN(TestSunLayers)
#include "test_sun_layers.moc"
