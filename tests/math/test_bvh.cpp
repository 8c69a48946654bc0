// The triangle BVH (geometry/bvh.h) against brute force: random rays through a triangle soup, a
// tessellated sphere and a flat grid (boxes of zero thickness) agree exactly on hit or miss and on
// the closest t within 1e-5; anyHit agrees with the closest hit's existence. Also the RayScene
// (render/ray_scene.h) sphere and plane against their analytic intersections.
#include "geometry/bvh.h"
#include "geometry/primitives.h"
#include "render/ray_scene.h"
#include "support/test_scenes.h"
#include "support/test_support.h"

#include <QTest>

#include <chrono>
#include <cmath>
#include <random>
#include <thread>

using namespace lookbench;
using lookbench::test::str;

namespace {

std::vector<BvhTriangle> soup(std::mt19937& rng, int count)
{
    std::uniform_real_distribution<float> pos(-2.0f, 2.0f), size(-0.3f, 0.3f);
    std::vector<BvhTriangle> out;
    for (int i = 0; i < count; ++i) {
        const glm::vec3 c(pos(rng), pos(rng), pos(rng));
        out.push_back({c + glm::vec3(size(rng), size(rng), size(rng)), c + glm::vec3(size(rng), size(rng), size(rng)),
                       c + glm::vec3(size(rng), size(rng), size(rng))});
    }
    return out;
}

std::vector<BvhTriangle> meshTriangles(const MeshData& mesh, const glm::mat4& world)
{
    std::vector<BvhTriangle> out;
    for (size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
        const auto p = [&](size_t k) { return glm::vec3(world * glm::vec4(mesh.vertices[mesh.indices[i + k]].position, 1.0f)); };
        out.push_back({p(0), p(1), p(2)});
    }
    return out;
}

// Rays from random points toward random targets inside the box [-2.5, 2.5]^3, a third of them
// axis-aligned (zero direction components: the slab test's edge case).
void compareRandomRays(const std::vector<BvhTriangle>& triangles, std::mt19937& rng, int rays, int* hits)
{
    const TriangleBvh bvh(triangles);
    QVERIFY(bvh.depth() <= TriangleBvh::kMaxDepth);
    std::uniform_real_distribution<float> pos(-2.5f, 2.5f);
    std::uniform_int_distribution<int> axis(0, 2);
    for (int r = 0; r < rays; ++r) {
        const glm::vec3 o(pos(rng) * 1.6f, pos(rng) * 1.6f, pos(rng) * 1.6f);
        glm::vec3 d = glm::vec3(pos(rng), pos(rng), pos(rng)) - o;
        if (r % 3 == 0) {
            const int a = axis(rng);
            d = glm::vec3(0.0f);
            d[a] = o[a] > 0.0f ? -1.0f : 1.0f;
        }
        d = glm::normalize(d);
        const auto brute = bruteForceClosestHit(triangles, o, d, 1e-6f, 100.0f);
        const auto fast = bvh.closestHit(o, d, 1e-6f, 100.0f);
        QCOMPARE(fast.has_value(), brute.has_value());
        QCOMPARE(bvh.anyHit(o, d, 1e-6f, 100.0f), brute.has_value());
        if (brute) {
            ++*hits;
            QVERIFY2(std::abs(fast->t - brute->t) <= 1e-5f, qPrintable(QString("t %1 vs %2").arg(fast->t).arg(brute->t)));
        }
    }
}

} // namespace

class BvhTest : public QObject {
    Q_OBJECT
private slots:
    void soupAgreesWithBruteForce()
    {
        std::mt19937 rng(7);
        int hits = 0;
        compareRandomRays(soup(rng, 3000), rng, 20000, &hits);
        qInfo("soup: %d of 20000 rays hit", hits);
        QVERIFY(hits > 2000); // the rays really test hits, not only misses
    }

    void sphereMeshAgreesWithBruteForce()
    {
        std::mt19937 rng(11);
        int hits = 0;
        compareRandomRays(meshTriangles(makeUvSphere(1.5f, 48, 24), glm::mat4(1.0f)), rng, 10000, &hits);
        QVERIFY(hits > 1000);
    }

    void flatGridAgreesWithBruteForce()
    {
        // A plane in y = 0: every box is flat, and axis-aligned rays along y hit it head on.
        std::mt19937 rng(13);
        int hits = 0;
        glm::mat4 world(1.0f);
        world[0][0] = world[2][2] = 4.0f;
        MeshData grid = makeGroundPlane(16, 1.0f);
        compareRandomRays(meshTriangles(grid, world), rng, 10000, &hits);
        QVERIFY(hits > 1000);
    }

    void emptyAndDegenerate()
    {
        const TriangleBvh empty(std::vector<BvhTriangle>{});
        QVERIFY(!empty.closestHit(glm::vec3(0.0f), glm::vec3(0, 0, 1), 0.0f, 10.0f));
        // All triangles at one point: one leaf, no split, and no hit (degenerate triangles).
        std::vector<BvhTriangle> same(100, BvhTriangle{glm::vec3(1.0f), glm::vec3(1.0f), glm::vec3(1.0f)});
        const TriangleBvh point(same);
        QVERIFY(point.depth() <= TriangleBvh::kMaxDepth);
        QVERIFY(!point.anyHit(glm::vec3(0.0f), glm::normalize(glm::vec3(1.0f)), 0.0f, 10.0f));
    }

    void raySceneSphereAndPlaneAreExact()
    {
        SceneDescription scene;
        scene.objects.showSphere = true;
        scene.objects.showPlane = true;
        scene.objects.sphereTransform.position = glm::vec3(0.5f, 2.0f, -1.0f);
        scene.objects.sphereTransform.scale = glm::vec3(0.75f);
        scene.objects.planeTransform = Transform{};
        scene.objects.planeTransform.scale = glm::vec3(40.0f, 1.0f, 40.0f);
        const render::RayScene rays(scene, nullptr);
        std::mt19937 rng(3);
        std::uniform_real_distribution<float> u(-1.0f, 1.0f);
        const glm::vec3 c = scene.objects.sphereTransform.position;
        int sphereHits = 0;
        for (int i = 0; i < 2000; ++i) {
            const glm::vec3 o(u(rng) * 3.0f, 6.0f + u(rng), 3.0f + u(rng));
            const glm::vec3 d = glm::normalize(c + glm::vec3(u(rng), u(rng), u(rng)) - o);
            const auto hit = rays.closestHit(o, d, 1e30f);
            QVERIFY2(hit.has_value(), qPrintable(QString("o %1 d %2").arg(QString(str(o))).arg(QString(str(d))))); // every ray goes down toward the plane or the sphere
            if (hit->object == render::RayObject::Sphere) {
                ++sphereHits;
                QVERIFY(std::abs(glm::length(hit->position - c) - 0.75f) < 1e-5f);
                QVERIFY(glm::length(hit->normal - (hit->position - c) / 0.75f) < 1e-4f);
            } else {
                QVERIFY(hit->object == render::RayObject::Plane);
                QVERIFY(std::abs(hit->position.y) < 1e-5f);
                // The plane is only hit where the segment from o misses the sphere.
                QVERIFY(!rays.occluded(o, d, hit->t * (1.0f - 1e-4f)));
            }
        }
        QVERIFY(sphereHits > 200);
        // Rays leaving the sphere's surface ignore the sphere; rays from the ground under it do not.
        const glm::vec3 top = c + glm::vec3(0.0f, 0.75f, 0.0f);
        QVERIFY(!rays.occluded(top, glm::vec3(0.0f, -1.0f, 0.0f), 1.0f)); // through itself: ignored (on it)
        QVERIFY(rays.occluded(glm::vec3(c.x, 1e-3f, c.z), glm::vec3(0.0f, 1.0f, 0.0f), 1e30f));
        QVERIFY(!rays.occluded(glm::vec3(c.x + 2.0f, 1e-3f, c.z), glm::vec3(0.0f, 1.0f, 0.0f), 1e30f));
    }

    // A cancelled build (closing the editor, a newer model) stops and leaves nothing half built: an
    // empty BVH, and no ModelRays at all; from another thread mid-build it stops within a node.
    void aCancelledBuildLeavesNothing()
    {
        std::mt19937 rng(7);
        const std::vector<BvhTriangle> triangles = soup(rng, 20000);
        const std::atomic<bool> cancelled{true}, running{false};
        QVERIFY(TriangleBvh(triangles, &cancelled).empty());
        QVERIFY(!TriangleBvh(triangles, &running).empty());
        const auto model = test::sphereMeshModel(1.0f, glm::vec3(0.0f));
        QVERIFY(render::buildModelRays(*model, &cancelled) == nullptr);
        QVERIFY(render::buildModelRays(*model, &running) != nullptr);

        const std::vector<BvhTriangle> many = soup(rng, 1000000);
        std::atomic<bool> stop{false};
        std::thread canceller([&] {
            std::this_thread::sleep_for(std::chrono::milliseconds(5));
            stop = true;
        });
        const TriangleBvh partial(many, &stop);
        canceller.join();
        QVERIFY(partial.empty());
        QVERIFY(partial.nodes().empty() && partial.originalIndex().empty());
    }
};

QTEST_APPLESS_MAIN(BvhTest)
#include "test_bvh.moc"
