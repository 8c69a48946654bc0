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

    void nonFiniteDataIsNeverCulled()
    {
        const float nan = std::numeric_limits<float>::quiet_NaN();
        QVERIFY(!outside({nan, 0.0f, -10.0f}, 1.0f));
        glm::mat4 broken(1.0f);
        broken[3][0] = std::numeric_limits<float>::infinity();
        QVERIFY(!outside({12.5f, 0.0f, -10.0f}, 1.0f, broken));
    }
};

QTEST_GUILESS_MAIN(FrustumCullingTest)
#include "test_frustum_culling.moc"
