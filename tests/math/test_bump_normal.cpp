// The CPU reference of bump from height (renderer/math/bump.h): against the analytic normal of a
// smooth height field, its sign convention (the normal leans away from rising height, toward the
// image's top when the height falls that way), strength scaling and a flat map's unchanged normal;
// the UV isotropy against the UV sphere's analytic one, which fades the height at the poles.
#include "math/bump.h"

#include <QTest>

#include <cmath>

using namespace lookbench;

class BumpNormalTest : public QObject {
    Q_OBJECT
private slots:
    void matchesTheAnalyticNormalOfASmoothField()
    {
        constexpr float k = 6.2831853f;
        const auto h = [&](glm::vec2 uv) { return 0.5f + 0.5f * std::sin(k * uv.x) * std::cos(k * uv.y); };
        const glm::vec2 texel(1.0f / 2048.0f);
        const float depth = 0.05f, strength = 1.5f;
        float worst = 0.0f;
        for (float u = 0.05f; u < 1.0f; u += 0.1f)
            for (float v = 0.05f; v < 1.0f; v += 0.1f) {
                const float dhdu = 0.5f * k * std::cos(k * u) * std::cos(k * v);
                const float dhdv = -0.5f * k * std::sin(k * u) * std::sin(k * v);
                const glm::vec3 analytic =
                    glm::normalize(glm::vec3(-strength * depth * dhdu, strength * depth * dhdv, 1.0f));
                const glm::vec3 n = bumpNormalTangentSpace(h, {u, v}, texel, depth, strength);
                worst = std::max(worst, glm::length(n - analytic));
            }
        qInfo("largest distance from the analytic normal: %.2e", worst);
        // Central differences are second order, (k texel)^2 / 6 of the slope (1.6e-6 here), plus the
        // float rounding of differences of nearby heights: measured 5.6e-6.
        QVERIFY(worst < 1e-4f);
    }

    void leansAwayFromRisingHeight()
    {
        const glm::vec2 texel(1.0f / 256.0f);
        const glm::vec3 risingRight = bumpNormalTangentSpace([](glm::vec2 uv) { return uv.x; }, {0.5f, 0.5f}, texel, 0.1f, 1.0f);
        QVERIFY(risingRight.x < 0.0f);
        QVERIFY(std::abs(risingRight.y) < 1e-6f);
        QVERIFY(std::abs(risingRight.x + 0.1f / std::sqrt(1.01f)) < 1e-5f);
        // Height rising toward the image's bottom (+v) falls toward its top (+y): the normal leans up.
        const glm::vec3 risingDown = bumpNormalTangentSpace([](glm::vec2 uv) { return uv.y; }, {0.5f, 0.5f}, texel, 0.1f, 1.0f);
        QVERIFY(risingDown.y > 0.0f);
        const glm::vec3 flat = bumpNormalTangentSpace([](glm::vec2) { return 0.7f; }, {0.3f, 0.3f}, texel, 0.1f, 4.0f);
        QCOMPARE(flat, glm::vec3(0.0f, 0.0f, 1.0f));
        const glm::vec3 none = bumpNormalTangentSpace([](glm::vec2 uv) { return uv.x; }, {0.5f, 0.5f}, texel, 0.1f, 0.0f);
        QCOMPARE(none, glm::vec3(0.0f, 0.0f, 1.0f));
    }

    void isotropyOfTheUvSphereFadesTheHeightAtThePoles()
    {
        // The UV sphere (geometry/primitives.h): u = phi / 2 pi, v = theta / pi, so |dP/du| = 2 pi
        // sin(theta) and |dP/dv| = pi. A pixel's footprint of (du, dv) in any orientation.
        for (const float thetaDegrees : {90.0f, 30.0f, 10.0f, 3.0f, 1.0f}) {
            const float theta = glm::radians(thetaDegrees), phi = 0.7f;
            const glm::vec3 dPdu = 6.2831853f * std::sin(theta) * glm::vec3(std::cos(phi), 0.0f, -std::sin(phi));
            const glm::vec3 dPdv = 3.1415927f * glm::vec3(std::cos(theta) * std::sin(phi), -std::sin(theta),
                                                          std::cos(theta) * std::cos(phi));
            const glm::vec2 duvdx(0.003f, 0.001f), duvdy(-0.0005f, 0.002f);
            const float iso = uvIsotropy(dPdu * duvdx.x + dPdv * duvdx.y, dPdu * duvdy.x + dPdv * duvdy.y, duvdx, duvdy);
            const float expected = std::min(2.0f * std::sin(theta), 1.0f) / std::max(2.0f * std::sin(theta), 1.0f);
            QVERIFY2(std::abs(iso - expected) < 1e-4f, qPrintable(QString("%1: %2 vs %3").arg(thetaDegrees).arg(iso).arg(expected)));
        }
        QCOMPARE(heightEffectAtIsotropy(0.5f), 1.0f);  // the equator keeps all of it
        QCOMPARE(heightEffectAtIsotropy(0.35f), 1.0f); // 10 degrees from the pole
        QCOMPARE(heightEffectAtIsotropy(0.05f), 0.0f); // 1.4 degrees: none
        QCOMPARE(uvIsotropy(glm::vec3(1, 0, 0), glm::vec3(0, 1, 0), glm::vec2(0.0f), glm::vec2(0.0f)), 1.0f);
    }
};

QTEST_APPLESS_MAIN(BumpNormalTest)
#include "test_bump_normal.moc"
