// The benchmark's scenes are what the issue describes (the tutorial's 7 x 7 grid, a 1M-triangle
// model) and the extra point lights they need shade like the first light. GL via a headless context.
#include "bench/bench_scenes.h"
#include "bench/bench_stats.h"
#include "support/headless_renderer.h"
#include "support/test_support.h"

#include <QTest>

#include <cmath>

using namespace lookbench;
using namespace lookbench::bench;

namespace {

// Scene-linear pixels of the sphere scene lit only by point lights (black environment, no gizmo
// is hit at the centre of the frame).
std::vector<float> render(const SceneDescription& scene)
{
    test::HeadlessRenderer gpu;
    return gpu.renderHdr(scene, 64, 64).rgb;
}

SceneDescription pointLitSphere()
{
    SceneDescription s;
    s.options.msaaSamples = 1;
    s.light.enabled = false;
    s.environment.background = BackgroundMode::SolidColor;
    s.environment.backgroundColor = glm::vec3(0.0f);
    s.material.roughness = 0.4f;
    return s;
}

double sum(const std::vector<float>& v)
{
    double s = 0.0;
    for (float x : v)
        s += x;
    return s;
}

} // namespace

class BenchScenesTest : public QObject {
    Q_OBJECT
    std::unique_ptr<HeadlessContext> m_context;
private slots:
    void initTestCase() { m_context = test::requireContext(); }

    void gridIsTheTutorialGrid()
    {
        const ModelData grid = makeSphereGridModel();
        QCOMPARE(grid.instances.size(), size_t(49));
        QCOMPARE(grid.materials.size(), size_t(49));
        for (int row = 0; row < 7; ++row)
            for (int col = 0; col < 7; ++col) {
                const int i = row * 7 + col;
                const ModelMaterial& m = grid.materials[size_t(grid.primitives[size_t(grid.instances[size_t(i)].primitive)].material)];
                QCOMPARE(m.material.metallic, float(row) / 7.0f);
                QCOMPARE(m.material.roughness, std::max(float(col) / 7.0f, 0.05f));
                const glm::vec3 p(grid.instances[size_t(i)].world[3]);
                QCOMPARE(p.x, (float(col) - 3.0f) * 2.5f);
                QCOMPARE(p.y, (float(row) - 3.0f) * 2.5f);
                QCOMPARE(p.z, -2.0f);
            }
        // 64 x 64 segments: 4225 vertices per sphere (the seam and poles are duplicated).
        QCOMPARE(grid.primitives.front().mesh.vertices.size(), size_t(65 * 65));
        const BenchSceneSetup setup = makeBenchScene(BenchScene::SphereGrid, {}, 16.0f / 9.0f);
        QCOMPARE(setup.scene.extraLights.size(), size_t(3));
        QCOMPARE(setup.scene.light.intensity, 300.0f);
    }

    void heightFieldHasAMillionTriangles()
    {
        QCOMPARE(makeHeightFieldModel(709).triangleCount(), size_t(1002528));
    }

    void extraLightShadesLikeTheFirstLight()
    {
        SceneDescription first = pointLitSphere();
        first.light.enabled = true;
        first.light.position = {0.5f, 0.8f, 4.0f}; // behind the camera: its gizmo is not in the frame
        SceneDescription extra = pointLitSphere();
        extra.extraLights.push_back(first.light);
        const auto a = render(first), b = render(extra);
        QCOMPARE(a.size(), b.size());
        QVERIFY(sum(a) > 1.0);
        double maxDiff = 0.0;
        for (size_t i = 0; i < a.size(); ++i)
            maxDiff = std::max(maxDiff, double(std::abs(a[i] - b[i])));
        // Same formula, same inputs: only the RGBA16F target's rounding could differ, and it does not.
        QCOMPARE(maxDiff, 0.0);
    }

    void extraLightsAddUpAndDisabledOnesCountNothing()
    {
        SceneDescription one = pointLitSphere();
        PointLight l;
        l.position = {-2.0f, 1.0f, 3.0f};
        one.extraLights.push_back(l);
        SceneDescription two = one;
        two.extraLights.push_back(l);
        SceneDescription withDisabled = one;
        PointLight off = l;
        off.enabled = false;
        withDisabled.extraLights.insert(withDisabled.extraLights.begin(), off);
        const auto a = render(one), b = render(two), c = render(withDisabled);
        QVERIFY(sum(a) > 1.0);
        // Twice the light is twice the radiance; RGBA16F keeps 11 significant bits (relative 2^-11
        // per value, the sum within 1e-3).
        QVERIFY2(std::abs(sum(b) / sum(a) - 2.0) < 1e-3, qPrintable(QString::number(sum(b) / sum(a))));
        QCOMPARE(sum(c), sum(a));
        SceneDescription none = pointLitSphere();
        QCOMPARE(sum(render(none)), 0.0);
    }

    void statsAreMedianAndRange()
    {
        const Stats odd = summarize({3.0, 1.0, 2.0});
        QCOMPARE(odd.median, 2.0);
        QCOMPARE(odd.min, 1.0);
        QCOMPARE(odd.max, 3.0);
        QCOMPARE(summarize({4.0, 1.0, 3.0, 2.0}).median, 2.5);
        QCOMPARE(summarize({}).count, 0);
    }
};

QTEST_GUILESS_MAIN(BenchScenesTest)
#include "test_bench_scenes.moc"
