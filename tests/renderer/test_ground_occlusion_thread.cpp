// The model's ground occlusion bake on its worker thread (issue 22, render/ground_occlusion_job.h):
//  - the worker's map equals the synchronous bake's, bit for bit (each texel is one thread's);
//  - a newer pose cancels the running bake mid-way, and the map handed out is the final pose's;
//  - a newer pose during a new model's BVH build keeps the build (one build for both poses);
//  - destroying the job mid-bake cancels and joins it;
//  - a background frame returns while the bake runs (the bake is held at its first row until the frame
//    is back: events, no timing), draws no stale map of a new model, and the next frame after the bake
//    uploads the map: the ground then equals a foreground renderer's frame bit for bit; a slide of the
//    model shows the previous map carried along until the new one lands.
#include "render/ground_occlusion.h"
#include "render/ground_occlusion_job.h"
#include "render/ray_scene.h"
#include "support/headless_renderer.h"
#include "support/test_environments.h"
#include "support/test_scenes.h"
#include "support/test_support.h"
#include "support/thread_gate.h"

#include <QTest>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstring>
#include <mutex>
#include <cmath>

using namespace lookbench;
using namespace lookbench::test;

namespace {
constexpr int kSize = 64;
constexpr float kRadius = 0.5f, kHeight = 0.8f;
const glm::vec3 kCentre(0.0f, kHeight, 0.0f);
// Long enough to wait for, not to stall the suite: 16k facets.
constexpr int kSegments = 128, kRings = 64;

SceneDescription modelScene()
{
    SceneDescription s = sphereOnGround(kRadius, kHeight);
    s.objects.showSphere = false;
    s.objects.showModel = true;
    s.options.multiScatter = false;
    s.options.contactOcclusion = true;
    s.material.ior = 1.0f;
    return s;
}

render::GroundOcclusionInputs inputsOf(const SceneDescription& s, const ModelData& model)
{
    return {&model, s.objects.modelTransform, s.objects.planeTransform, {}};
}

bool sameMap(const render::GroundOcclusionMap& a, const render::GroundOcclusionMap& b)
{
    return a.size == b.size && a.occlusion.size() == b.occlusion.size() && a.uvFromWorld == b.uvFromWorld &&
           std::memcmp(a.occlusion.data(), b.occlusion.data(), a.occlusion.size() * sizeof(float)) == 0;
}

// Waits (events from the bake thread, 5 minutes at most) until `done` holds.
template <typename F> bool waitFor(std::mutex& mutex, std::condition_variable& cv, F done)
{
    std::unique_lock lock(mutex);
    return cv.wait_for(lock, std::chrono::minutes(5), done);
}

double groundSum(const HdrFrame& f)
{
    double s = 0.0;
    for (float v : f.rgb)
        s += v;
    return s;
}
} // namespace

class GroundOcclusionThreadTest : public QObject {
    Q_OBJECT
    std::unique_ptr<HeadlessContext> m_context;

private slots:
    void initTestCase() { m_context = requireContext(); }

    void workerBakeEqualsTheSynchronousBake()
    {
        const auto model = sphereMeshModel(kRadius, kCentre, kSegments, kRings);
        const render::GroundOcclusionInputs in = inputsOf(modelScene(), *model);
        render::GroundOcclusionJob job;
        job.request(model, in);
        job.wait();
        const std::optional<render::GroundOcclusionJob::Result> r = job.take();
        QVERIFY(r.has_value());
        QVERIFY(r->inputs == in);
        const render::GroundOcclusionMap sync = render::bakeGroundOcclusion(in);
        QCOMPARE(r->map.size, 64);
        QVERIFY(sameMap(r->map, sync));
        QVERIFY(!job.take()); // handed out once
        const render::GroundOcclusionJob::Status s = job.status();
        QCOMPARE(s.baked, 1);
        QCOMPARE(s.cancelled, 0);
        QVERIFY(!s.running);
        qInfo("%zu facets: %.0f ms on the worker", model->primitives[0].mesh.indices.size() / 3, s.lastBakeMs);
    }

    // The second pose arrives from the bake's own first row (the bake is then certainly running): the
    // first bake ends cancelled, the map handed out is the second pose's, as the synchronous bake's.
    void newerPoseCancelsTheRunningBake()
    {
        const auto model = sphereMeshModel(kRadius, kCentre, kSegments, kRings);
        render::GroundOcclusionInputs first = inputsOf(modelScene(), *model), second = first;
        second.modelTransform.position = glm::vec3(0.3f, 0.2f, -0.1f);
        second.modelTransform.rotationDegrees = glm::vec3(0.0f, 30.0f, 10.0f);
        std::atomic<bool> moved{false}; // before the job: the worker's listener outlives no capture
        render::GroundOcclusionJob job;
        job.setListener([&] {
            if (!moved.exchange(true))
                job.request(model, second);
        });
        job.request(model, first);
        QTRY_VERIFY_WITH_TIMEOUT(moved.load(), 300000);
        job.wait();
        const auto r = job.take();
        QVERIFY(r.has_value());
        QVERIFY(r->inputs == second);
        QVERIFY(sameMap(r->map, render::bakeGroundOcclusion(second)));
        const render::GroundOcclusionJob::Status s = job.status();
        QCOMPARE(s.cancelled, 1);
        QCOMPARE(s.baked, 1);
        // A new model while a bake runs: the bake is dropped and nothing is handed out.
        job.request(model, first);
        job.forgetModel();
        job.wait();
        QVERIFY(!job.take());
    }

    // A new pose while a new model's BVH is being built cancels the bake, not the build: the next bake
    // reuses the BVH (one build for both poses), where a cancelled build would start again from zero
    // on every frame of a drag. 262144 triangles: the build takes long enough that the second request
    // (20 ms later) arrives during it.
    void newerPoseKeepsTheBvhBuild()
    {
        const auto model = sphereMeshModel(kRadius, kCentre, 512, 256);
        render::GroundOcclusionInputs first = inputsOf(modelScene(), *model), second = first;
        second.modelTransform.position = glm::vec3(0.3f, 0.2f, -0.1f);
        const int builtBefore = render::modelRaysBuilt();
        render::GroundOcclusionJob job;
        job.request(model, first);
        QTest::qWait(20);
        job.request(model, second);
        job.wait();
        const auto r = job.take();
        QVERIFY(r.has_value());
        QVERIFY(r->inputs == second);
        QCOMPARE(render::modelRaysBuilt() - builtBefore, 1);
    }

    // Destroyed at its first row: the destructor cancels the bake and joins the worker; no map, no
    // note from the worker afterwards.
    void destroyedMidBakeCancelsAndJoins()
    {
        const auto model = sphereMeshModel(kRadius, kCentre, kSegments, kRings);
        test::ThreadGate gate; // before the job, so a failed check's early return joins the worker first
        std::atomic<int> notes{0};
        auto job = std::make_unique<render::GroundOcclusionJob>();
        job->setListener([&] {
            if (notes.fetch_add(1) == 0)
                gate.waitOpen();
        });
        job->request(model, inputsOf(modelScene(), *model));
        {
            std::unique_lock lock(gate.mutex);
            QVERIFY(gate.changed.wait_for(lock, std::chrono::minutes(5), [&] { return gate.reached; }));
        }
        QVERIFY(job->status().running);
        gate.release();
        job.reset(); // joins
        const int after = notes.load();
        QTest::qWait(50);
        QCOMPARE(notes.load(), after);
    }

    void backgroundFramesDoNotWaitForTheBake()
    {
        // What the worker's listener captures comes first, so it outlives the renderers' workers even
        // when a failed check returns early.
        test::ThreadGate gate;
        std::mutex mutex;
        std::condition_variable noted;
        std::atomic<bool> armed{true};
        HeadlessRenderer fg(makeConstantEnvironment(glm::vec3(1.0f)));
        HeadlessRenderer bg(makeConstantEnvironment(glm::vec3(1.0f)));
        const auto model = sphereMeshModel(kRadius, kCentre, kSegments, kRings);
        fg.renderer.setModel(model);
        bg.renderer.setModel(model);
        SceneDescription scene = modelScene();
        SceneDescription noContact = scene;
        noContact.options.contactOcclusion = false;
        const HdrFrame expected = fg.renderHdr(scene, kSize, kSize);
        const HdrFrame unoccluded = fg.renderHdr(noContact, kSize, kSize);
        QVERIFY(groundSum(expected) < groundSum(unoccluded) - 1.0); // the map darkens the ground

        // Armed, the next note from the worker holds it until the frame is back: whether that note is
        // a row of the new bake or the end of an older one, the new bake cannot end before release.
        bg.renderer.setBackgroundWork(true);
        bg.renderer.setBackgroundListener([&] {
            if (armed.exchange(false))
                gate.waitOpen();
            std::lock_guard lock(mutex);
            noted.notify_all();
        });
        const HdrFrame during = bg.renderHdr(scene, kSize, kSize);
        {
            std::unique_lock lock(gate.mutex);
            QVERIFY(gate.changed.wait_for(lock, std::chrono::minutes(5), [&] { return gate.reached; }));
        }
        const BackgroundWorkStatus running = bg.renderer.backgroundWorkStatus();
        gate.release();
        QVERIFY(running.running);
        QCOMPARE(running.groundOcclusionBakes, 0);
        // A new model shows no map until its own is baked: the ground as without contact occlusion.
        QVERIFY(during.rgb == unoccluded.rgb);
        QVERIFY(waitFor(mutex, noted, [&] { return bg.renderer.backgroundWorkStatus().ready; }));
        const HdrFrame after = bg.renderHdr(scene, kSize, kSize);
        QVERIFY(after.rgb == expected.rgb);
        QCOMPARE(bg.renderer.backgroundWorkStatus().groundOcclusionBakes, 1);

        // A slide along the ground: while the new bake runs the old map is carried along, so the frame
        // is already the moved model's (the same map, shifted: equal within half-float rounding).
        SceneDescription slid = scene;
        slid.objects.modelTransform.position = glm::vec3(0.25f, 0.0f, -0.15f);
        const HdrFrame slidExpected = fg.renderHdr(slid, kSize, kSize);
        {
            std::lock_guard lock(gate.mutex);
            gate.open = false;
            gate.reached = false;
        }
        armed.store(true);
        const HdrFrame slidDuring = bg.renderHdr(slid, kSize, kSize);
        {
            std::unique_lock lock(gate.mutex);
            QVERIFY(gate.changed.wait_for(lock, std::chrono::minutes(5), [&] { return gate.reached; }));
        }
        QVERIFY(bg.renderer.backgroundWorkStatus().running);
        gate.release();
        // Equal but for rays of a texel leaving from float positions a rounding apart (1/256 each).
        double worst = 0.0, sum = 0.0;
        for (size_t i = 0; i < slidExpected.rgb.size(); ++i) {
            const double d = std::abs(slidDuring.rgb[i] - slidExpected.rgb[i]);
            worst = std::max(worst, d);
            sum += d;
        }
        const double mean = sum / double(slidExpected.rgb.size());
        qInfo("slid model, carried map vs its own: mean |difference| %.6f, worst %.5f", mean, worst);
        QVERIFY(mean < 1e-5);
        QVERIFY(worst < 2e-3);
        QVERIFY(waitFor(mutex, noted, [&] { return bg.renderer.backgroundWorkStatus().ready; }));
        QVERIFY(bg.renderHdr(slid, kSize, kSize).rgb == slidExpected.rgb);
    }
};

QTEST_MAIN(GroundOcclusionThreadTest)
#include "test_ground_occlusion_thread.moc"
