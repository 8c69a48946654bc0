// The CPU reference of KHR_materials_volume (math/volume_transmission.h) against closed forms:
// Beer-Lambert as glTF writes it, and the Sample Viewer's refracted lookup through a flat slab.
#include "math/volume_transmission.h"

#include <QTest>

#include <cmath>
#include <limits>

using namespace lookbench;

class VolumeReferenceTest : public QObject {
    Q_OBJECT
private slots:
    // T = c^(x / d): the colour at one distance, its square at two, nothing absorbed at zero.
    void beerLambertIsGltfsPower()
    {
        const glm::dvec3 c(0.2, 0.5, 0.9);
        const glm::dvec3 sigma = volume::absorptionCoefficient(c, 0.5);
        for (double x : {0.0, 0.25, 0.5, 1.0, 3.0})
            for (int i = 0; i < 3; ++i)
                QVERIFY(std::abs(volume::volumeTransmittance(sigma, x)[i] - std::pow(c[i], x / 0.5)) < 1e-12);
        // Infinite, zero and negative distances absorb nothing; white never absorbs; black is finite.
        const double inf = std::numeric_limits<double>::infinity();
        for (double d : {inf, 0.0, -1.0})
            QCOMPARE(volume::absorptionCoefficient(c, d), glm::dvec3(0.0));
        QCOMPARE(volume::absorptionCoefficient(glm::dvec3(1.0), 0.1), glm::dvec3(0.0));
        const glm::dvec3 black = volume::absorptionCoefficient(glm::dvec3(0.0), 1.0);
        QVERIFY(std::isfinite(black.x) && black.x > 13.0);
        QCOMPARE(volume::volumeTransmittance(black, 0.0), glm::dvec3(1.0));
        const glm::dvec3 nan = volume::absorptionCoefficient(glm::dvec3(std::nan("")), 1.0);
        QCOMPARE(nan, glm::dvec3(0.0));
    }

    // A flat slab z in [-t, 0] seen from the eye at angle theta: the refracted ray (Snell) crosses
    // t / cos(theta_t) inside, and the lookup points from the eye to where it comes out.
    void slabLookupIsSnell()
    {
        const double ior = 1.5, t = 0.4, theta = 0.6;
        const glm::dvec3 P(0.0), N(0.0, 0.0, 1.0);
        const glm::dvec3 V(std::sin(theta), 0.0, std::cos(theta));
        const glm::dvec3 eye = P + 3.0 * V;
        const glm::dvec3 sigma = volume::absorptionCoefficient(glm::dvec3(0.5), 1.0);
        const volume::VolumeLookup l = volume::volumeTransmissionLookup(P, N, V, eye, ior, t, glm::dvec3(1.0), sigma);
        const double thetaT = std::asin(std::sin(theta) / ior);
        const glm::dvec3 exit = P + glm::dvec3(-std::sin(thetaT), 0.0, -std::cos(thetaT)) * t;
        QVERIFY(glm::length(l.direction - glm::normalize(exit - eye)) < 1e-12);
        QVERIFY(std::abs(l.pathLength - t) < 1e-12); // the Sample Viewer travels the thickness along the ray
        QVERIFY(std::abs(l.transmittance.x - std::pow(0.5, t)) < 1e-12);
        // Scaled by the mesh's transform; zero thickness looks straight through (-V), like a thin surface
        // seen from the eye, with nothing absorbed.
        const volume::VolumeLookup scaled = volume::volumeTransmissionLookup(P, N, V, eye, ior, t, glm::dvec3(2.0), sigma);
        QVERIFY(std::abs(scaled.pathLength - 2.0 * t) < 1e-12);
        const volume::VolumeLookup none = volume::volumeTransmissionLookup(P, N, V, eye, ior, 0.0, glm::dvec3(1.0), sigma);
        QVERIFY(glm::length(none.direction + V) < 1e-12);
        QCOMPARE(none.transmittance, glm::dvec3(1.0));
        QCOMPARE(volume::transmittedRadianceFactor(glm::dvec3(0.5, 1.0, 1.0), l),
                 glm::dvec3(0.5, 1.0, 1.0) * l.transmittance);
    }

    void transmissionRoughnessFollowsTheIor()
    {
        QCOMPARE(volume::transmissionRoughness(0.4, 1.5), 0.4);
        QCOMPARE(volume::transmissionRoughness(0.4, 1.0), 0.0);
        QVERIFY(std::abs(volume::transmissionRoughness(0.4, 1.25) - 0.2) < 1e-12);
        QCOMPARE(volume::transmissionRoughness(0.4, 3.0), 0.4);
    }
};

QTEST_GUILESS_MAIN(VolumeReferenceTest)
#include "test_volume_reference.moc"
