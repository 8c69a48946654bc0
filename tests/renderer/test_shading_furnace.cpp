// White furnace: a constant white environment (radiance 1 in every map) must shade a white sphere,
// dielectric or metal, at any roughness, as exactly 1 when multiple scattering is compensated
// (Fdez-Aguera 2019: FssEss + FmsEms + diffuse share = 1 identically). Without the compensation the
// rough metal loses energy: that difference is what the toggle is for.
#include "support/headless_renderer.h"
#include "support/test_environments.h"
#include "support/test_scenes.h"
#include "support/test_support.h"

#include <QTest>

#include <algorithm>
#include <cmath>

using namespace lookbench;
using namespace lookbench::test;

namespace {
constexpr int kSize = 64;
// The result is stored in RGBA16F: 1.0 is exact, but intermediate products rounded to half in the
// resolve can land one ulp either side (2^-10 just below 1), and the shader computes in fp32 with a
// relative error of a few 1e-7: 2e-3 covers both with margin and would still catch a 1 % energy loss.
constexpr float kFurnaceTolerance = 2e-3f;

struct Extremes {
    float min = 1e9f, max = -1e9f, mean = 0.0f;
};

Extremes sphereExtremes(const HdrFrame& f)
{
    // The sphere covers the centre disc; the sky (also 1) is excluded so the test is about shading.
    Extremes e;
    int n = 0;
    const float r = 0.25f * float(std::min(f.width, f.height));
    for (int y = 0; y < f.height; ++y)
        for (int x = 0; x < f.width; ++x) {
            const float dx = float(x) + 0.5f - 0.5f * float(f.width), dy = float(y) + 0.5f - 0.5f * float(f.height);
            if (dx * dx + dy * dy > r * r)
                continue;
            for (int c = 0; c < 3; ++c) {
                const float v = f.at(x, y)[c];
                e.min = std::min(e.min, v);
                e.max = std::max(e.max, v);
                e.mean += v;
                ++n;
            }
        }
    e.mean /= float(std::max(n, 1));
    return e;
}
} // namespace

class ShadingFurnaceTest : public QObject {
    Q_OBJECT
    std::unique_ptr<HeadlessContext> m_context;

private slots:
    void initTestCase() { m_context = requireContext(); }

    void whiteFurnaceStaysWhite_data()
    {
        QTest::addColumn<float>("metallic");
        QTest::addColumn<float>("roughness");
        for (float metallic : {0.0f, 1.0f})
            for (float roughness : {0.0f, 0.25f, 0.5f, 0.75f, 1.0f})
                QTest::addRow("%s r=%.2f", metallic > 0 ? "metal" : "dielectric", double(roughness))
                    << metallic << roughness;
    }
    void whiteFurnaceStaysWhite()
    {
        QFETCH(float, metallic);
        QFETCH(float, roughness);
        HeadlessRenderer gpu(makeConstantEnvironment(glm::vec3(1.0f)));
        SceneDescription scene = bareScene();
        scene.material.baseColor = glm::vec3(1.0f);
        scene.material.metallic = metallic;
        scene.material.roughness = roughness;
        scene.options.multiScatter = true;
        const HdrFrame f = gpu.renderHdr(scene, kSize, kSize);
        const Extremes e = sphereExtremes(f);
        qInfo("furnace metallic %.0f roughness %.2f: min %.6f max %.6f", double(metallic), double(roughness),
              double(e.min), double(e.max));
        QVERIFY2(std::abs(e.min - 1.0f) <= kFurnaceTolerance && std::abs(e.max - 1.0f) <= kFurnaceTolerance,
                 qPrintable(QString("min %1 max %2").arg(e.min, 0, 'g', 7).arg(e.max, 0, 'g', 7)));
        QVERIFY(gpu.renderer.lastFrame().shaderKey.find("USE_MULTISCATTER") != std::string::npos);
    }

    void singleScatterLosesEnergyOnRoughMetal()
    {
        HeadlessRenderer gpu(makeConstantEnvironment(glm::vec3(1.0f)));
        SceneDescription scene = bareScene();
        scene.material.baseColor = glm::vec3(1.0f);
        scene.material.metallic = 1.0f;
        scene.material.roughness = 1.0f;
        scene.options.multiScatter = false;
        const Extremes off = sphereExtremes(gpu.renderHdr(scene, kSize, kSize));
        qInfo("single scatter, rough metal: mean %.4f", double(off.mean));
        // E_ss of GGX at alpha = 1 averages well under 0.9 (Kulla & Conty 2017, fig. 2).
        QVERIFY2(off.mean < 0.9f, qPrintable(QString::number(off.mean)));
        QVERIFY(off.max <= 1.0f + kFurnaceTolerance);
        QVERIFY(gpu.renderer.lastFrame().shaderKey.find("USE_MULTISCATTER") == std::string::npos);
    }
};

QTEST_GUILESS_MAIN(ShadingFurnaceTest)
#include "test_shading_furnace.moc"
