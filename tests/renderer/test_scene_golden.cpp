// Golden image of a whole frame: a textured-free but fully featured scene (six-colour environment,
// point light and gizmo, a half-metal sphere and the ground plane, MSAA) compared texel by texel with
// tests/data/scene_golden_sphere.exr. Modes: compare (default) or update with
// LOOKBENCH_UPDATE_GOLDEN=1, which rewrites the file from this build and passes.
//
// Tolerance: RMS 2e-3 and max 0.08 over RGB. llvmpipe reproduces the image exactly (measured 0), but
// another GL driver may differ in transcendental precision (pow, exp2: ~1e-6 relative) and in MSAA
// coverage along silhouettes (up to one sample in four, 0.25 of an edge pixel's contrast, on a few
// pixels); the RMS bound stays far below what a shading change produces (roughness 0.35 -> 0.40 gives
// RMS 0.037 on llvmpipe, checked below so the comparison is known to be able to fail).
#include "support/headless_renderer.h"
#include "support/test_environments.h"
#include "support/test_scenes.h"
#include "support/test_support.h"

#include <OpenImageIO/imageio.h>

#include <QTest>

#include <cmath>

using namespace lookbench;
using namespace lookbench::test;

namespace {
constexpr int kWidth = 128, kHeight = 96;
constexpr double kMaxRms = 2e-3, kMaxAbs = 0.08;

SceneDescription goldenScene(float roughness)
{
    SceneDescription s = bareScene();
    s.camera.pitchDegrees = 15.0f;
    s.camera.distance = 4.0f;
    s.objects.showPlane = true;
    s.light.enabled = true;
    s.light.position = glm::vec3(2.0f, 2.5f, 2.0f);
    s.light.intensity = 15.0f;
    s.material.baseColor = glm::vec3(0.9f, 0.6f, 0.3f);
    s.material.metallic = 0.5f;
    s.material.roughness = roughness;
    s.environment.rotationDegrees = 30.0f;
    return s;
}

struct Difference {
    double rms = 0.0, maxAbs = 0.0;
};

Difference compare(const std::vector<float>& a, const std::vector<float>& b)
{
    Difference d;
    for (size_t i = 0; i < a.size(); ++i) {
        const double e = std::abs(double(a[i]) - double(b[i]));
        d.rms += e * e;
        d.maxAbs = std::max(d.maxAbs, e);
    }
    d.rms = std::sqrt(d.rms / double(std::max<size_t>(a.size(), 1)));
    return d;
}
} // namespace

class SceneGoldenTest : public QObject {
    Q_OBJECT
    std::unique_ptr<HeadlessContext> m_context;

private slots:
    void initTestCase() { m_context = requireContext(); }

    void sphereAndPlaneMatchTheGolden()
    {
        HeadlessRenderer gpu(makeFaceEnvironment(sixColours()));
        const HdrFrame frame = gpu.renderHdr(goldenScene(0.35f), kWidth, kHeight);
        QVERIFY(frame.allFinite());
        const std::string path = testDataPath("scene_golden_sphere.exr");

        if (qEnvironmentVariableIntValue("LOOKBENCH_UPDATE_GOLDEN") == 1) {
            auto out = OIIO::ImageOutput::create(path);
            OIIO::ImageSpec spec(kWidth, kHeight, 3, OIIO::TypeDesc::FLOAT);
            QVERIFY(out && out->open(path, spec) && out->write_image(OIIO::TypeDesc::FLOAT, frame.rgb.data()) &&
                    out->close());
            qInfo("updated %s", path.c_str());
            return;
        }
        auto in = OIIO::ImageInput::open(path);
        QVERIFY2(in, qPrintable(QString::fromStdString(path + ": missing golden (run with LOOKBENCH_UPDATE_GOLDEN=1)")));
        QCOMPARE(in->spec().width, kWidth);
        QCOMPARE(in->spec().height, kHeight);
        std::vector<float> golden(size_t(kWidth) * kHeight * 3);
        QVERIFY(in->read_image(0, 0, 0, 3, OIIO::TypeDesc::FLOAT, golden.data()));
        const Difference d = compare(frame.rgb, golden);
        qInfo("golden: RMS %.3g, max abs %.3g", d.rms, d.maxAbs);
        QVERIFY2(d.rms <= kMaxRms && d.maxAbs <= kMaxAbs, qPrintable(QString("RMS %1 max %2").arg(d.rms).arg(d.maxAbs)));

        // The same comparison rejects a small shading change.
        const HdrFrame rougher = gpu.renderHdr(goldenScene(0.40f), kWidth, kHeight);
        const Difference changed = compare(rougher.rgb, golden);
        qInfo("roughness 0.40 against the golden: RMS %.3g, max abs %.3g", changed.rms, changed.maxAbs);
        QVERIFY(changed.rms > kMaxRms);
    }
};

QTEST_GUILESS_MAIN(SceneGoldenTest)
#include "test_scene_golden.moc"
