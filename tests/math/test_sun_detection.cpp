// The sun of a HDRI (math/sun_detection.h, math/sun_split.h, issue 22) on synthetic sun-and-sky
// environments with a known disc (math/sun_sky.h): direction, angular radius and
// irradiance against the disc put in, across the lat-long seam and at the poles, with NaN and Inf
// texels, on tiny and sun-free images; the split takes out exactly the light's irradiance. And the
// shipped HDRIs: sunset.exr has a sun.
#include "image/hdr_image.h"
#include "math/constants.h"
#include "math/sun_detection.h"
#include "math/sun_split.h"
#include "math/sun_sky.h"
#include "support/test_support.h"

#include <QTest>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

using namespace lookbench;

namespace {

double angleDegrees(const glm::vec3& a, const glm::vec3& b)
{
    return std::acos(std::clamp(double(glm::dot(glm::normalize(a), glm::normalize(b))), -1.0, 1.0)) * 180.0 / kPi;
}

glm::vec3 fromElevationAzimuth(double elevationDegrees, double azimuthDegrees)
{
    const double e = elevationDegrees * kPi / 180.0, a = azimuthDegrees * kPi / 180.0;
    return glm::vec3(float(std::cos(e) * std::cos(a)), float(std::sin(e)), float(std::cos(e) * std::sin(a)));
}

// Tolerances: direction within a tenth of a texel-ish angle, irradiance within 1 %, radius within 15 %
// (the disc is 3 texels across at 0.5 degrees: its second moment is what the rim's sampling moves).
constexpr double kDirectionToleranceDegrees = 0.05;
constexpr double kIrradianceTolerance = 0.01;
constexpr double kRadiusTolerance = 0.15;

void checkKnownSun(const SunSky& sky, int width, int height, const char* label)
{
    const HdrImage image = makeSunSky(sky, width, height);
    const SunDetection found = detectSun(image);
    QVERIFY2(found.sun.present, (std::string(label) + ": " + describeSun(found)).c_str());
    const double angle = angleDegrees(found.sun.direction, sky.sunDirection);
    const double power = double(sunLuminance(found.sun.irradiance)) / double(sunLuminance(sky.sunIrradiance)) - 1.0;
    const double radius = found.angularRadiusDegrees / double(sky.sunRadiusDegrees) - 1.0;
    qInfo("%s: direction off by %.4f deg, irradiance %+.3f %%, radius %.3f deg (%+.1f %%), share %.1f %%, peak/median %.3g",
          label, angle, 100.0 * power, found.angularRadiusDegrees, 100.0 * radius, 100.0 * found.powerShare,
          found.peakOverMedian);
    QVERIFY2(angle < kDirectionToleranceDegrees, label);
    QVERIFY2(std::abs(power) < kIrradianceTolerance, label);
    QVERIFY2(std::abs(radius) < kRadiusTolerance, label);
    // The split takes out exactly what the light puts back, and leaves no sun behind.
    const HdrImage removed = removeSun(image, found);
    const glm::dvec3 taken = removedIrradiance(image, removed);
    for (int c = 0; c < 3; ++c)
        QVERIFY2(std::abs(taken[c] / double(found.sun.irradiance[c]) - 1.0) < 1e-4, label);
    float peak = 0.0f;
    for (const glm::vec3& p : removed.pixels)
        peak = std::max(peak, std::max(p.r, std::max(p.g, p.b)));
    QVERIFY2(peak <= 1.01f * std::max(sky.horizon.b, std::max(sky.zenith.b, sky.ground.r)), label);
    QVERIFY2(!detectSun(removed).sun.present, label);
}

} // namespace

class TestSunDetection : public QObject {
    Q_OBJECT
private slots:
    void knownDiscs()
    {
        for (float size : {0.5f, 3.0f}) {
            SunSky sky;
            sky.sunRadiusDegrees = size;
            sky.sunDirection = fromElevationAzimuth(31.0, 57.0);
            checkKnownSun(sky, 1024, 512, size < 1.0f ? "0.5 deg sun, 31 deg up" : "3 deg sun, 31 deg up");
        }
        // A low sun, a large image, a sun of a few texels.
        SunSky low;
        low.sunDirection = fromElevationAzimuth(4.0, -120.0);
        low.sunIrradiance = glm::vec3(8.0f, 5.0f, 2.0f);
        checkKnownSun(low, 2048, 1024, "low sun, 2048 x 1024");
        SunSky coarse;
        coarse.sunRadiusDegrees = 3.0f;
        checkKnownSun(coarse, 256, 128, "3 deg sun, 256 x 128");
    }

    void seamAndPoles()
    {
        SunSky seam; // on the lat-long seam (u = 0 = 1: azimuth 180 degrees)
        seam.sunDirection = fromElevationAzimuth(20.0, 180.0);
        checkKnownSun(seam, 1024, 512, "on the seam");
        SunSky seam3 = seam;
        seam3.sunRadiusDegrees = 3.0f;
        checkKnownSun(seam3, 1024, 512, "3 deg on the seam");
        SunSky pole; // at the zenith: the disc covers every texel of the top rows
        pole.sunDirection = glm::vec3(0.0f, 1.0f, 0.0f);
        pole.sunRadiusDegrees = 3.0f;
        checkKnownSun(pole, 1024, 512, "at the zenith");
        SunSky nearPole;
        nearPole.sunDirection = fromElevationAzimuth(89.6, 33.0);
        checkKnownSun(nearPole, 1024, 512, "0.4 deg from the zenith");
        SunSky nadir; // below: a light under a glass floor
        nadir.sunDirection = glm::vec3(0.0f, -1.0f, 0.0f);
        nadir.sunRadiusDegrees = 3.0f;
        checkKnownSun(nadir, 1024, 512, "at the nadir");
    }

    void hostileTexels()
    {
        SunSky sky;
        sky.sunDirection = fromElevationAzimuth(40.0, 10.0);
        HdrImage image = makeSunSky(sky, 512, 256);
        const SunDetection clean = detectSun(image);
        QVERIFY(clean.sun.present);
        // NaN and Inf (what the loaders set to 0) are 0 here too: an Inf texel is no sun.
        const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
        image.at(3, 200) = glm::vec3(inf);
        image.at(400, 20) = glm::vec3(nan, 1.0f, inf);
        image.at(100, 100) = glm::vec3(-inf);
        const SunDetection dirty = detectSun(image);
        QVERIFY(dirty.sun.present);
        QVERIFY(angleDegrees(dirty.sun.direction, clean.sun.direction) < 1e-3);
        QVERIFY(std::abs(dirty.sun.irradiance.g / clean.sun.irradiance.g - 1.0f) < 1e-4f);
        // A NaN inside the disc becomes the fill like its neighbours; texels outside the sun are kept.
        std::vector<bool> inSun(image.pixels.size(), false);
        for (const std::uint32_t i : dirty.texels)
            inSun[i] = true;
        const std::uint32_t brightest = *std::max_element(dirty.texels.begin(), dirty.texels.end(), [&](std::uint32_t a, std::uint32_t b) {
            return image.pixels[a].g < image.pixels[b].g;
        });
        QVERIFY(image.pixels[brightest].g > 1000.0f); // inside the disc (its radiance is about 1e5)
        image.pixels[brightest] = glm::vec3(nan);
        const HdrImage removed = removeSun(image, dirty);
        for (size_t i = 0; i < image.pixels.size(); ++i) {
            const glm::vec3 p = removed.pixels[i];
            if (inSun[i]) {
                QVERIFY(std::isfinite(p.r) && std::isfinite(p.g) && std::isfinite(p.b));
                QVERIFY(p.g <= dirty.fill.g);
            } else {
                QVERIFY(std::memcmp(&p, &image.pixels[i], sizeof p) == 0);
            }
        }
    }

    void noSun()
    {
        // Sun-free skies: the smooth sky alone, a uniform one, black, tiny and empty images.
        SunSky sky;
        sky.sunIrradiance = glm::vec3(0.0f);
        const SunDetection smooth = detectSun(makeSunSky(sky, 512, 256));
        qInfo("smooth sky: %s", describeSun(smooth).c_str());
        QVERIFY(!smooth.sun.present && !smooth.reason.empty());
        const auto uniform = makeHdrImage(64, 32, [](int, int) { return glm::vec3(1.0f); });
        QVERIFY(!detectSun(uniform).sun.present);
        const auto black = makeHdrImage(64, 32, [](int, int) { return glm::vec3(0.0f); });
        QCOMPARE(detectSun(black).reason, std::string("the environment is black"));
        QVERIFY(!detectSun(makeHdrImage(1, 1, [](int, int) { return glm::vec3(1e6f); })).sun.present);
        QVERIFY(!detectSun(makeHdrImage(2, 1, [](int, int) { return glm::vec3(1e6f); })).sun.present);
        QVERIFY(!detectSun(HdrImage{}).sun.present);
        // Many small lights of equal power (a studio's softboxes): none is dominant.
        const auto studio = makeHdrImage(256, 128, [](int x, int y) {
            return (x % 32 < 3 && y % 32 < 3) ? glm::vec3(500.0f) : glm::vec3(0.5f);
        });
        const SunDetection many = detectSun(studio);
        qInfo("sixteen equal lights: %s", describeSun(many).c_str());
        QVERIFY(!many.sun.present);
        // A sun too faint for its sky: 0.2 % of the power.
        SunSky faint;
        faint.sunIrradiance = glm::vec3(0.02f);
        QVERIFY(!detectSun(makeSunSky(faint, 512, 256)).sun.present);
        // No sun: removeSun leaves the image as it is.
        const HdrImage same = removeSun(studio, many);
        QVERIFY(same.pixels == studio.pixels);
    }

    void shippedHdris()
    {
        for (const char* name : {"sunset.exr", "studio.exr", "forest.exr"}) {
            std::string error;
            const auto image = loadHdri(test::resourcePath(std::string("hdri/") + name), nullptr, &error);
            QVERIFY2(image, error.c_str());
            const SunDetection found = detectSun(*image);
            qInfo("%s: %s (share %.1f %%, dominance %.3g, peak/median %.3g)", name, describeSun(found).c_str(),
                  100.0 * found.powerShare, found.dominance, found.peakOverMedian);
            if (std::string(name) == "sunset.exr") {
                QVERIFY2(found.sun.present, describeSun(found).c_str());
                const HdrImage removed = removeSun(*image, found);
                const glm::dvec3 taken = removedIrradiance(*image, removed);
                QVERIFY(std::abs(taken.g / double(found.sun.irradiance.g) - 1.0) < 1e-4);
            }
        }
    }
};

QTEST_APPLESS_MAIN(TestSunDetection)
#include "test_sun_detection.moc"
