// View-frustum culling of draw bounds (renderer/scene/frustum.h): what lies wholly beyond one clip
// plane is culled; what crosses the view, encloses the eye or has non-finite corners is kept.
#include "scene/frustum.h"

#include <glm/gtc/matrix_transform.hpp>

#include <QTest>

#include <limits>

using namespace lookbench;

namespace {
// The eye at the origin looking down -Z, 90 degrees vertical field of view, square, near 0.1, far 100:
// at distance d the view spans x and y in [-d, d].
glm::mat4 clipFromWorld()
{
    return glm::perspective(glm::radians(90.0f), 1.0f, 0.1f, 100.0f) *
           glm::lookAt(glm::vec3(0.0f), glm::vec3(0.0f, 0.0f, -1.0f), glm::vec3(0.0f, 1.0f, 0.0f));
}

bool outside(const glm::vec3& centre, float halfSize, const glm::mat4& model = glm::mat4(1.0f))
{
    return boxOutsideFrustum(clipFromWorld() * model, centre - glm::vec3(halfSize), centre + glm::vec3(halfSize));
}
} // namespace

class FrustumCullingTest : public QObject {
    Q_OBJECT
private slots:
    void boxInViewIsKept() { QVERIFY(!outside({0.0f, 0.0f, -10.0f}, 1.0f)); }

    void boxBeyondEachSideIsCulled()
    {
        // A box of half size 1 at distance 10 reaches distance 11, where the view ends at |x|, |y| = 11:
        // centred at 12.5 it is wholly outside, at 11.5 its near corner is inside.
        QVERIFY(outside({12.5f, 0.0f, -10.0f}, 1.0f));
        QVERIFY(outside({-12.5f, 0.0f, -10.0f}, 1.0f));
        QVERIFY(outside({0.0f, 12.5f, -10.0f}, 1.0f));
        QVERIFY(outside({0.0f, -12.5f, -10.0f}, 1.0f));
        QVERIFY(!outside({11.5f, 0.0f, -10.0f}, 1.0f));
        QVERIFY(outside({0.0f, 0.0f, -150.0f}, 1.0f)); // beyond the far plane
        QVERIFY(outside({0.0f, 0.0f, 10.0f}, 1.0f));   // behind the eye (w < 0 at every corner)
    }

    void boxAcrossAnEdgeIsKept()
    {
        QVERIFY(!outside({10.5f, 0.0f, -10.0f}, 1.0f)); // straddles x = 10
        QVERIFY(!outside({0.0f, 0.0f, -100.5f}, 1.0f)); // straddles the far plane
        QVERIFY(!outside({0.0f, 0.0f, 0.0f}, 1.0f));    // encloses the eye
    }

    void modelMatrixMovesTheBox()
    {
        const glm::mat4 model = glm::translate(glm::mat4(1.0f), glm::vec3(30.0f, 0.0f, 0.0f));
        QVERIFY(outside({0.0f, 0.0f, -10.0f}, 1.0f, model));
        QVERIFY(!outside({-30.0f, 0.0f, -10.0f}, 1.0f, model));
    }

    void sphereBeyondAPlaneIsCulledWhereItsBoxIsNot()
    {
        // A unit sphere at (11.8, 0, -10): its box's far corner (10.8, -11) is inside the view
        // (|x| <= 11 at distance 11), but the sphere's centre lies 1.27 beyond the plane x = -z.
        const glm::vec3 c(11.8f, 0.0f, -10.0f);
        QVERIFY(!outside(c, 1.0f));
        QVERIFY(sphereOutsideFrustum(clipFromWorld(), c, 1.0f));
        QVERIFY(!sphereOutsideFrustum(clipFromWorld(), {11.0f, 0.0f, -10.0f}, 1.0f)); // reaches in
        QVERIFY(!sphereOutsideFrustum(clipFromWorld(), {0.0f, 0.0f, 0.0f}, 0.5f));    // holds the eye
        QVERIFY(sphereOutsideFrustum(clipFromWorld(), {0.0f, 0.0f, 10.0f}, 1.0f));    // behind the eye
        QVERIFY(sphereOutsideFrustum(clipFromWorld(), {0.0f, 0.0f, -150.0f}, 1.0f));  // beyond far
        // Under a non-uniform scale the local-space planes keep the test exact: x scaled by 3 puts a
        // local unit sphere at x = 4 (world x from 9 to 15) across the edge, at 6 (15 to 21) outside.
        const glm::mat4 stretch = glm::scale(glm::mat4(1.0f), glm::vec3(3.0f, 1.0f, 1.0f));
        const glm::mat4 clip = clipFromWorld() * stretch;
        QVERIFY(!sphereOutsideFrustum(clip, {4.0f, 0.0f, -10.0f}, 1.0f));
        QVERIFY(sphereOutsideFrustum(clip, {6.0f, 0.0f, -10.0f}, 1.0f));
    }

    void nonFiniteDataIsNeverCulled()
    {
        const float nan = std::numeric_limits<float>::quiet_NaN();
        QVERIFY(!outside({nan, 0.0f, -10.0f}, 1.0f));
        glm::mat4 broken(1.0f);
        broken[3][0] = std::numeric_limits<float>::infinity();
        QVERIFY(!outside({12.5f, 0.0f, -10.0f}, 1.0f, broken));
        QVERIFY(!sphereOutsideFrustum(clipFromWorld() * broken, {12.5f, 0.0f, -10.0f}, 1.0f));
        QVERIFY(!sphereOutsideFrustum(clipFromWorld(), {nan, 0.0f, -10.0f}, 1.0f));
    }
};

QTEST_GUILESS_MAIN(FrustumCullingTest)
#include "test_frustum_culling.moc"
