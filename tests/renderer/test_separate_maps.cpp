// Separate roughness / metallic / occlusion maps on the GPU: packed into the ORM layout on load, so a
// roughness map in channel A of an RGBA file renders the same pixels as the same data in an ORM map's
// G, with the same program (no permutation bit of their own); other sizes are resampled and said so;
// a missing file is reported by name and the rest of the material still renders.
#include "support/headless_renderer.h"
#include "support/test_environments.h"
#include "support/test_scenes.h"
#include "support/test_support.h"

#include <OpenImageIO/typedesc.h>
#include <QTest>

#include <algorithm>
#include <cmath>

using namespace lookbench;
using namespace lookbench::test;

namespace {
constexpr int kSize = 64;

// Roughness across the texture: 0.05 at the left, 1 at the right (8-bit codes).
float roughnessAt(int x, int w) { return std::round((0.05f + 0.95f * float(x) / float(w - 1)) * 255.0f) / 255.0f; }

std::string writeMap(const TempDir& dir, const std::string& name, int w, bool inAlpha)
{
    std::vector<float> px;
    for (int y = 0; y < w; ++y)
        for (int x = 0; x < w; ++x) {
            const float r = roughnessAt(x, w);
            if (inAlpha)
                px.insert(px.end(), {0.2f, 0.9f, 0.4f, r}); // decoys in R, G, B
            else
                px.insert(px.end(), {1.0f, r, 1.0f, 1.0f}); // ORM: no occlusion, metallic factor alone
        }
    const std::string path = dir.file(name);
    if (!writeImageFile(path, w, w, 4, OIIO::TypeDesc::UINT8, px))
        qFatal("cannot write %s", path.c_str());
    return path;
}

SceneDescription mapScene()
{
    SceneDescription s = bareScene();
    s.options.msaaSamples = 1;
    s.light.enabled = true;
    s.light.position = glm::vec3(1.5f, 1.0f, 3.0f);
    s.light.intensity = 6.0f;
    s.material.baseColor = glm::vec3(0.6f, 0.4f, 0.3f);
    s.material.metallic = 0.5f;
    s.material.roughness = 1.0f;
    return s;
}

double worstDifference(const HdrFrame& a, const HdrFrame& b)
{
    double worst = 0.0;
    for (size_t i = 0; i < a.rgb.size(); ++i)
        worst = std::max(worst, double(std::abs(a.rgb[i] - b.rgb[i])) / std::max(1.0, double(std::abs(b.rgb[i]))));
    return worst;
}
} // namespace

class SeparateMapsTest : public QObject {
    Q_OBJECT
    std::unique_ptr<HeadlessContext> m_context;

private slots:
    void initTestCase() { m_context = requireContext(); }

    void roughnessInAlphaMatchesOrmGreen()
    {
        TempDir dir;
        HeadlessRenderer gpu(makeFaceEnvironment(sixColours()));
        SceneDescription orm = mapScene(), separate = mapScene(), plain = mapScene();
        orm.material.texture(TextureSlot::Orm).path = writeMap(dir, "orm.png", 64, false);
        separate.material.texture(TextureSlot::Roughness) =
            TextureRef{writeMap(dir, "rough.png", 64, true), TextureColorSpace::Raw, {}, TextureChannel::A};
        const HdrFrame a = gpu.renderHdr(orm, kSize, kSize);
        const std::string ormKey = gpu.renderer.lastFrame().shaderKey;
        const HdrFrame b = gpu.renderHdr(separate, kSize, kSize);
        const std::string separateKey = gpu.renderer.lastFrame().shaderKey;
        const HdrFrame c = gpu.renderHdr(plain, kSize, kSize);
        QVERIFY(gpu.renderer.takeTextureErrors().empty());
        const double packed = worstDifference(b, a), untextured = worstDifference(c, a);
        qInfo("roughness in A vs the same data in ORM G: worst %.2e (untextured vs ORM: %.3f); key %s", packed,
              untextured, separateKey.c_str());
        QCOMPARE(separateKey, ormKey); // the same program: HAS_ORM_MAP, nothing new
        QVERIFY2(separateKey.find("HAS_ORM_MAP") != std::string::npos, separateKey.c_str());
        // 8-bit codes pack into an RGBA8 texture of the same codes as the ORM file's: the same texels,
        // mips and filtering, so the same pixels.
        QVERIFY2(packed < 1e-6, qPrintable(QString::number(packed)));
        QVERIFY2(untextured > 0.05, qPrintable(QString::number(untextured))); // the map matters at all
    }

    void otherSizesAreResampledAndNoted()
    {
        TempDir dir;
        HeadlessRenderer gpu(makeFaceEnvironment(sixColours()));
        SceneDescription s = mapScene();
        s.material.texture(TextureSlot::Orm).path = writeMap(dir, "orm.png", 64, false);
        s.material.texture(TextureSlot::Metallic) =
            TextureRef{writeMap(dir, "metal.png", 16, true), TextureColorSpace::Raw, {}, TextureChannel::R};
        const HdrFrame f = gpu.renderHdr(s, kSize, kSize);
        QVERIFY(f.allFinite());
        bool noted = false;
        for (const std::string& n : gpu.renderer.takeTextureNotes())
            noted = noted || n.find("metal.png: 16x16 resampled to 64x64") != std::string::npos;
        QVERIFY(noted);
    }

    void missingFileIsReportedAndTheRestRenders()
    {
        TempDir dir;
        HeadlessRenderer gpu(makeFaceEnvironment(sixColours()));
        SceneDescription s = mapScene(), orm = mapScene();
        orm.material.texture(TextureSlot::Orm).path = writeMap(dir, "orm.png", 64, false);
        s.material.texture(TextureSlot::Orm) = orm.material.texture(TextureSlot::Orm);
        s.material.texture(TextureSlot::Occlusion).path = dir.file("missing.png");
        const HdrFrame withMissing = gpu.renderHdr(s, kSize, kSize);
        const std::vector<std::string> errors = gpu.renderer.takeTextureErrors();
        QCOMPARE(errors.size(), size_t(1));
        QVERIFY2(errors[0].rfind(dir.file("missing.png") + ": ", 0) == 0, errors[0].c_str());
        const HdrFrame ormOnly = gpu.renderHdr(orm, kSize, kSize);
        // The missing map is left out: its channel falls back to the ORM map's, as if it were not named.
        const double worst = worstDifference(withMissing, ormOnly);
        QVERIFY2(worst < 1e-6, qPrintable(QString::number(worst)));
    }
};

QTEST_GUILESS_MAIN(SeparateMapsTest)
#include "test_separate_maps.moc"
