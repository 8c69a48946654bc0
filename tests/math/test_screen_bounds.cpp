// The coverage rectangle of a frame's draws (renderer/scene/screen_bounds.h): every point of a
// bounded mesh projects inside it (the frame clears and resolves nothing outside), it is tight
// for a sphere (where the box alone would be 1.34x wider), and it falls back to the whole
// viewport where a bound reaches the eye or the data is not finite.
#include "scene/screen_bounds.h"

#include <glm/gtc/matrix_transform.hpp>

#include <QTest>

#include <cmath>
#include <limits>
#include <random>

using namespace lookbench;

namespace {
constexpr int kWidth = 1920, kHeight = 1080;

glm::mat4 view()
{
    return glm::lookAt(glm::vec3(0.0f, 0.0f, 3.5f), glm::vec3(0.0f), glm::vec3(0.0f, 1.0f, 0.0f));
}

glm::mat4 projection()
{
    return glm::perspective(glm::radians(45.0f), float(kWidth) / float(kHeight), 0.05f, 100.0f);
}

// Window position of a world point, as GL's viewport transform gives it.
glm::dvec2 windowOf(const glm::vec3& world)
{
    const glm::dvec4 clip = glm::dmat4(projection()) * glm::dmat4(view()) * glm::dvec4(glm::dvec3(world), 1.0);
    return {(clip.x / clip.w * 0.5 + 0.5) * kWidth, (clip.y / clip.w * 0.5 + 0.5) * kHeight};
}

bool inside(const PixelRect& r, const glm::dvec2& p)
{
    return p.x >= r.x0 && p.x <= r.x1 && p.y >= r.y0 && p.y <= r.y1;
}

// The unit sphere's bounds as GpuMesh gives them: its box and the sphere about its centre.
PixelRect unitSphereRect(const glm::mat4& world)
{
    ScreenCoverage cover(view(), projection(), kWidth, kHeight);
    cover.add(world, glm::vec3(-1.0f), glm::vec3(1.0f), glm::vec3(0.0f), 1.0f);
    return cover.rect();
}

// Points on the unit sphere, uniformly spread (a fixed seed: the same points every run).
std::vector<glm::vec3> spherePoints(int count)
{
    std::mt19937 rng(7);
    std::normal_distribution<float> n;
    std::vector<glm::vec3> out;
    for (int i = 0; i < count; ++i)
        out.push_back(glm::normalize(glm::vec3(n(rng), n(rng), n(rng))));
    return out;
}
} // namespace

class ScreenBoundsTest : public QObject {
    Q_OBJECT
private slots:
    void sphereRectHoldsTheSphereAndIsTight()
    {
        // Centred, off to a corner, scaled and sheared: every surface point inside, and the rectangle
        // at most the 1-pixel margin and rounding (2 px) beyond the points' own extent.
        const glm::mat4 shear = glm::mat4(glm::vec4(1.0f, 0.0f, 0.0f, 0.0f), glm::vec4(0.4f, 1.0f, 0.0f, 0.0f),
                                          glm::vec4(0.0f, 0.0f, 1.0f, 0.0f), glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
        const glm::mat4 worlds[] = {
            glm::mat4(1.0f),
            glm::translate(glm::mat4(1.0f), glm::vec3(1.6f, 0.9f, -1.0f)),
            glm::scale(glm::translate(glm::mat4(1.0f), glm::vec3(-0.8f, -0.3f, 0.0f)), glm::vec3(0.5f)),
            glm::translate(glm::mat4(1.0f), glm::vec3(0.5f, 0.0f, -4.0f)) * shear,
        };
        const auto points = spherePoints(20000);
        for (const glm::mat4& world : worlds) {
            const PixelRect r = unitSphereRect(world);
            QVERIFY(!r.empty());
            glm::dvec2 lo(1e9), hi(-1e9);
            for (const glm::vec3& p : points) {
                const glm::dvec2 w = windowOf(glm::vec3(world * glm::vec4(p, 1.0f)));
                // Off-screen parts are clipped: their pixels are the viewport's edge ones.
                QVERIFY2(inside(r, glm::clamp(w, glm::dvec2(0.0), glm::dvec2(kWidth, kHeight))), qPrintable(QString("point at %1, %2 outside [%3, %4) x [%5, %6)")
                                                      .arg(w.x).arg(w.y).arg(r.x0).arg(r.x1).arg(r.y0).arg(r.y1)));
                lo = glm::min(lo, w);
                hi = glm::max(hi, w);
            }
            // Sheared, the radius bound is Gershgorin's (larger than the true stretch): safe, not tight.
            if (world == worlds[3])
                continue;
            lo = glm::max(lo, glm::dvec2(0.0));
            hi = glm::min(hi, glm::dvec2(kWidth, kHeight));
            QVERIFY(r.x0 >= lo.x - 2.5 && r.y0 >= lo.y - 2.5);
            QVERIFY(r.x1 <= hi.x + 2.5 && r.y1 <= hi.y + 2.5);
        }
    }

    void sphereBoundBeatsTheBox()
    {
        // The preview sphere's rig: the unit sphere 3.5 away. Its box's near corners project 1.34x as
        // wide as the sphere's silhouette; the rectangle follows the silhouette.
        const PixelRect r = unitSphereRect(glm::mat4(1.0f));
        const double silhouetteHalfWidth = kHeight / 2.0 / std::tan(glm::radians(22.5)) / std::sqrt(3.5 * 3.5 - 1.0);
        QVERIFY(std::abs((r.x1 - r.x0) / 2.0 - silhouetteHalfWidth) <= 2.0);
        QVERIFY(r.area() < (long long)(kWidth) * kHeight / 2);
    }

    void boxRectHoldsItsCorners()
    {
        // A flat box (the ground plane's bounds, turned) below the eye: its corners inside.
        ScreenCoverage cover(view(), projection(), kWidth, kHeight);
        const glm::mat4 world = glm::rotate(glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, -1.0f, 0.0f)),
                                            glm::radians(20.0f), glm::vec3(0.0f, 1.0f, 0.0f));
        cover.add(world, glm::vec3(-1.5f, 0.0f, -1.5f), glm::vec3(1.5f, 0.0f, 1.5f), glm::vec3(0.0f), 2.13f);
        const PixelRect r = cover.rect();
        QVERIFY(!r.empty());
        for (int c = 0; c < 4; ++c) {
            const glm::vec3 corner((c & 1) ? 1.5f : -1.5f, 0.0f, (c & 2) ? 1.5f : -1.5f);
            glm::dvec2 w = windowOf(glm::vec3(world * glm::vec4(corner, 1.0f)));
            w = glm::clamp(w, glm::dvec2(0.0), glm::dvec2(kWidth, kHeight));
            QVERIFY(inside(r, w));
        }
    }

    void boundsReachingTheEyeCoverTheViewport()
    {
        // Eye inside the sphere and inside the box: nothing safe to project, so the whole viewport.
        ScreenCoverage cover(view(), projection(), kWidth, kHeight);
        cover.add(glm::scale(glm::mat4(1.0f), glm::vec3(5.0f)), glm::vec3(-1.0f), glm::vec3(1.0f), glm::vec3(0.0f), 1.0f);
        QVERIFY(cover.coversViewport());
        // A box crossing the eye's plane beside the view (corners behind it), sphere too big to use.
        ScreenCoverage side(view(), projection(), kWidth, kHeight);
        side.add(glm::translate(glm::mat4(1.0f), glm::vec3(2.0f, 0.0f, 3.5f)), glm::vec3(-1.0f), glm::vec3(1.0f),
                 glm::vec3(0.0f), 1.8f);
        QVERIFY(side.coversViewport());
    }

    void nonFiniteDataCoversTheViewport()
    {
        const float nan = std::numeric_limits<float>::quiet_NaN();
        ScreenCoverage cover(view(), projection(), kWidth, kHeight);
        glm::mat4 broken(1.0f);
        broken[3][0] = nan;
        cover.add(broken, glm::vec3(-1.0f), glm::vec3(1.0f), glm::vec3(0.0f), 1.0f);
        QVERIFY(cover.coversViewport());
        ScreenCoverage radius(view(), projection(), kWidth, kHeight);
        radius.add(glm::mat4(1.0f), glm::vec3(-1.0f, -1.0f, nan), glm::vec3(1.0f), glm::vec3(0.0f), nan);
        QVERIFY(radius.coversViewport());
    }

    void unionAndOffScreen()
    {
        ScreenCoverage cover(view(), projection(), kWidth, kHeight);
        QVERIFY(cover.rect().empty()); // nothing drawn: no pixel covered
        // Beside the view (not culled here, but projecting off-screen): adds nothing.
        cover.add(glm::translate(glm::mat4(1.0f), glm::vec3(9.0f, 0.0f, 0.0f)), glm::vec3(-1.0f), glm::vec3(1.0f),
                  glm::vec3(0.0f), 1.0f);
        QVERIFY(cover.rect().empty());
        const glm::mat4 left = glm::translate(glm::mat4(1.0f), glm::vec3(-1.5f, 0.0f, 0.0f));
        const glm::mat4 right = glm::translate(glm::mat4(1.0f), glm::vec3(1.5f, 0.5f, 0.0f));
        cover.add(left, glm::vec3(-0.2f), glm::vec3(0.2f), glm::vec3(0.0f), 0.35f);
        cover.add(right, glm::vec3(-0.2f), glm::vec3(0.2f), glm::vec3(0.0f), 0.35f);
        const PixelRect a = unitSphereRect(glm::scale(left, glm::vec3(0.2f)));
        const PixelRect b = unitSphereRect(glm::scale(right, glm::vec3(0.2f)));
        const PixelRect u = cover.rect();
        QVERIFY(u.x0 <= std::min(a.x0, b.x0) && u.x1 >= std::max(a.x1, b.x1));
        QVERIFY(u.y0 <= std::min(a.y0, b.y0) && u.y1 >= std::max(a.y1, b.y1));
        QVERIFY(!cover.coversViewport());
    }

    void bandsPartitionTheRest()
    {
        // Every pixel of the outer rectangle lies in exactly one of the inner one and its bands.
        const PixelRect outer{0, 0, 40, 30};
        for (const PixelRect& inner : {PixelRect{5, 7, 31, 20}, PixelRect{0, 0, 40, 12}, PixelRect{0, 0, 40, 30},
                                       PixelRect{12, 0, 13, 30}, PixelRect{}}) {
            const auto bands = bandsAround(outer, inner);
            for (int y = 0; y < 30; ++y)
                for (int x = 0; x < 40; ++x) {
                    const auto holds = [&](const PixelRect& r) { return x >= r.x0 && x < r.x1 && y >= r.y0 && y < r.y1; };
                    int n = holds(inner) ? 1 : 0;
                    for (const PixelRect& b : bands)
                        n += holds(b) ? 1 : 0;
                    QCOMPARE(n, 1);
                }
        }
    }
};

QTEST_GUILESS_MAIN(ScreenBoundsTest)
#include "test_screen_bounds.moc"
