// Material textures that would render wrong without a word: wider than the GPU's texture limit (they
// rendered black), float files with NaN and Inf, colour with straight alpha. Each loads, says what
// was changed in one note naming the file, and shades as its pixels say.
#include "support/headless_renderer.h"
#include "support/test_environments.h"
#include "support/test_scenes.h"
#include "support/test_support.h"

#include <OpenImageIO/imageio.h>
#include <QTest>

using namespace lookbench;
using namespace lookbench::test;

namespace {
constexpr int kSize = 64;

void writeImage(const std::string& path, int w, int h, int channels, OIIO::TypeDesc stored, const std::vector<float>& px)
{
    QVERIFY(writeImageFile(path, w, h, channels, stored.basetype, px));
}

// The sphere's centre pixel lit by a constant white environment, no light, with base colour from `texture`.
glm::vec3 centreWith(SceneRenderer& renderer, const std::string& texture, TextureColorSpace space)
{
    SceneDescription scene = bareScene();
    scene.material.baseColor = glm::vec3(1.0f);
    scene.material.metallic = 0.0f;
    scene.material.roughness = 1.0f;
    scene.material.texture(TextureSlot::BaseColor).path = texture;
    scene.material.texture(TextureSlot::BaseColor).colorSpace = space;
    return renderHdr(renderer, scene, kSize, kSize).centre();
}
} // namespace

class HostileTexturesTest : public QObject {
    Q_OBJECT
    std::unique_ptr<HeadlessContext> m_context;

private slots:
    void initTestCase() { m_context = requireContext(); }

    void aTextureWiderThanTheLimitIsReducedNotBlack()
    {
        GLint limit = 0;
        glGetIntegerv(GL_MAX_TEXTURE_SIZE, &limit);
        TempDir dir;
        const int w = limit + 16, h = 2; // one strip, just past the limit
        writeImage(dir.file("wide.exr"), w, h, 3, OIIO::TypeDesc::HALF, std::vector<float>(size_t(w) * h * 3, 0.5f));
        HeadlessRenderer gpu(makeConstantEnvironment(glm::vec3(1.0f)));
        const glm::vec3 c = centreWith(gpu.renderer, dir.file("wide.exr"), TextureColorSpace::Linear);
        QVERIFY(gpu.renderer.takeTextureErrors().empty());
        QCOMPARE(gpu.renderer.takeTextureNotes(),
                 std::vector<std::string>{dir.file("wide.exr") + ": reduced 2x from " + std::to_string(w) + "x2 to " +
                                          std::to_string(w / 2) + "x1 to fit the GPU limit of " + std::to_string(limit) +
                                          " per side"});
        // Albedo 0.5 under radiance 1: about 0.5 (plus a little specular), never black.
        QVERIFY2(c.r > 0.4f && c.r < 0.7f, qPrintable(QString::number(c.r)));
    }
    void nanAndInfInAFloatTextureAreZeroedAndNoted()
    {
        TempDir dir;
        const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
        std::vector<float> px(4 * 4 * 3, 0.5f);
        px[0] = nan;
        px[4] = inf;
        writeImage(dir.file("bad.exr"), 4, 4, 3, OIIO::TypeDesc::FLOAT, px);
        HeadlessRenderer gpu(makeConstantEnvironment(glm::vec3(1.0f)));
        SceneDescription scene = bareScene();
        scene.material.texture(TextureSlot::BaseColor).path = dir.file("bad.exr");
        scene.material.texture(TextureSlot::BaseColor).colorSpace = TextureColorSpace::Linear;
        const HdrFrame f = gpu.renderHdr(scene, kSize, kSize);
        QVERIFY(f.allFinite());
        QCOMPARE(gpu.renderer.takeTextureNotes(),
                 std::vector<std::string>{dir.file("bad.exr") + ": set 2 NaN or Inf channel values to 0"});
    }
    void straightAlphaDoesNotDarkenColour()
    {
        TempDir dir;
        // Colour 0.5 (linear data) with alpha 0.1: premultiplied it would shade as 0.05.
        std::vector<float> px;
        for (int i = 0; i < 16; ++i)
            px.insert(px.end(), {0.5f, 0.5f, 0.5f, 0.1f});
        writeImage(dir.file("alpha.png"), 4, 4, 4, OIIO::TypeDesc::UINT8, px);
        writeImage(dir.file("opaque.png"), 4, 4, 3, OIIO::TypeDesc::UINT8,
                   std::vector<float>(4 * 4 * 3, 0.5f));
        HeadlessRenderer gpu(makeConstantEnvironment(glm::vec3(1.0f)));
        const glm::vec3 withAlpha = centreWith(gpu.renderer, dir.file("alpha.png"), TextureColorSpace::Linear);
        const glm::vec3 opaque = centreWith(gpu.renderer, dir.file("opaque.png"), TextureColorSpace::Linear);
        QVERIFY(gpu.renderer.takeTextureErrors().empty());
        QCOMPARE(withAlpha, opaque); // the material is opaque: alpha plays no part in its colour
    }
};

QTEST_GUILESS_MAIN(HostileTexturesTest)
#include "test_hostile_textures.moc"
