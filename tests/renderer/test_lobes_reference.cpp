// The reference mode against the real-time path per layered lobe (docs/lobe-*.md): the Monte Carlo
// estimate evaluates the coat and the sheen over the environment's base level
// (shaders/reference/layered_bsdf.glsl) where the real-time path uses the split sum at the coat's
// roughness and irradiance times the sheen albedo. The RMS difference is printed per lobe (the
// figures of the docs pages) and bounded: in a constant environment both must agree (the
// approximations are exact there up to the LUTs), in the studio HDRI the error stays near the base's.
#include "render/reference_renderer.h"
#include "support/headless_renderer.h"
#include "support/test_environments.h"
#include "support/test_scenes.h"
#include "support/test_support.h"

#include <QTest>

#include <cmath>

using namespace lookbench;
using namespace lookbench::test;

namespace {
constexpr int kSize = 48;

// SmoothBase: the base alone at the coat's roughness 0.1, the split sum's own error at that
// roughness, which the coat's error is to be read against.
enum Lobes { BaseOnly = 0, Coat = 1, Sheen = 2, Specular = 4, All = 7, RoughCoat = 8, SmoothBase = 16 };

SceneDescription lobeScene(int lobes)
{
    SceneDescription s = bareScene();
    s.options.msaaSamples = 1;
    s.options.multiScatter = true;
    s.material.baseColor = glm::vec3(0.5f, 0.1f, 0.08f);
    s.material.roughness = (lobes & SmoothBase) ? 0.1f : 0.6f;
    if (lobes & (Coat | RoughCoat)) {
        s.material.clearcoat = 1.0f;
        s.material.clearcoatRoughness = (lobes & RoughCoat) ? 0.4f : 0.1f;
    }
    if (lobes & Sheen) {
        s.material.sheenColor = glm::vec3(0.9f, 0.8f, 1.0f);
        s.material.sheenRoughness = 0.5f;
    }
    if (lobes & Specular) {
        s.material.specular = 0.6f;
        s.material.specularColor = glm::vec3(0.5f, 1.0f, 1.0f);
    }
    return s;
}

ReferenceStats converge(ReferenceRenderer& reference, const SceneDescription& scene, int spp)
{
    ReferenceSettings settings = reference.settings();
    settings.maxSamplesPerPixel = spp;
    reference.setSettings(settings);
    while (reference.wantsMoreFrames(scene, kSize, kSize))
        reference.render(scene, RenderTarget{0, kSize, kSize});
    return reference.stats();
}
} // namespace

class LobesReferenceTest : public QObject {
    Q_OBJECT
    std::unique_ptr<HeadlessContext> m_context;

private slots:
    void initTestCase() { m_context = requireContext(); }

    void rmsPerLobe_data()
    {
        QTest::addColumn<int>("lobes");
        QTest::addColumn<bool>("studio");
        QTest::addColumn<double>("bound");
        // Bounds on the relative RMS: about 1.3 times the measured value (printed; docs/lobe-*.md).
        // Constant environment: the lobes' approximations are exact there but for the tables; what
        // is left is the reference base BRDF's own grazing excess (its Lambert term is not coupled
        // to the specular albedo), which the lobes on top dilute. Studio: the split sum's error on
        // the small bright softboxes grows as the roughness falls, for the coat as for a base of
        // the same roughness (0.98 for the base at 0.1 against 0.75 for the coat at 0.1).
        const struct {
            int lobes;
            const char* name;
            double constantBound, studioBound;
        } rows[] = {{BaseOnly, "base", 0.13, 0.45},          {SmoothBase, "base r=0.1", 0.2, 1.3},
                    {Coat, "coat", 0.05, 1.0},               {RoughCoat, "coat r=0.4", 0.08, 0.85},
                    {Sheen, "sheen", 0.04, 0.22},            {Specular, "specular", 0.09, 0.32},
                    {All, "all", 0.03, 0.45}};
        for (const auto& r : rows) {
            QTest::addRow("%s constant", r.name) << r.lobes << false << r.constantBound;
            QTest::addRow("%s studio", r.name) << r.lobes << true << r.studioBound;
        }
    }
    void rmsPerLobe()
    {
        QFETCH(int, lobes);
        QFETCH(bool, studio);
        QFETCH(double, bound);
        HeadlessRenderer gpu(studio ? nullptr : makeConstantEnvironment(glm::vec3(1.0f)));
        if (studio)
            gpu.renderer.setEnvironment(bakeShippedHdriSmall(gpu.shaders, "studio.exr"));
        ReferenceRenderer reference(gpu.shaders, gpu.renderer);
        const ReferenceStats st = converge(reference, lobeScene(lobes), 256);
        qInfo("lobes %d, %s: RMS %.5f, relative RMS %.4f over %.0f px (%d spp)", lobes, studio ? "studio" : "constant",
              st.rmsDifference, st.rmsRelativeDifference, st.objectPixels, st.samplesPerPixel);
        QVERIFY(st.objectPixels > 0.1 * kSize * kSize);
        QVERIFY(std::isfinite(st.rmsDifference));
        QVERIFY2(st.rmsRelativeDifference < bound, qPrintable(QString::number(st.rmsRelativeDifference)));
    }
};

QTEST_GUILESS_MAIN(LobesReferenceTest)
#include "test_lobes_reference.moc"
