// Preset thumbnails under the fixed reference rig (renderer/preview): every built-in preset renders
// finite, in-range pixels that show the sphere, and matches its golden PNG in tests/data/thumbnails/
// (64 x 64, 8-bit). Modes: compare (default) or LOOKBENCH_UPDATE_GOLDEN=1, which rewrites the goldens
// from this build and passes.
//
// Tolerance, in 8-bit code values: mean absolute difference <= 1.0 and max <= 64 per channel.
// llvmpipe reproduces the goldens exactly (measured 0 / 0 on re-runs), but another GL driver differs in
// (1) MSAA sample positions, which GL leaves to the implementation: a silhouette pixel may then cover
// one sample in four more or less of sphere vs background, up to a quarter of the full 255 contrast
// (64); (2) texture filtering precision (8-bit bilinear weights on many GPUs) and mip selection from
// derivatives, a few codes on the high-frequency preset textures; (3) transcendental rounding
// (pow, exp2: ~1e-6 relative), invisible at 8 bits. The mean is what catches a shading change: edge
// pixels are ~4% of a 64 x 64 sphere, so (1) moves the mean by well under 1 code, while a roughness
// factor change of 0.1 moves it by 1.26 (glossy plastic), 1.59 (gold) and 9.0 (chrome) on llvmpipe
// (checked below, so the comparison is known to be able to fail).
#include "display/display_image.h"
#include "material/preset_library.h"
#include "preview/thumbnail_renderer.h"
#include "support/test_support.h"

#include <OpenImageIO/imageio.h>

#include <QTest>

#include <cmath>
#include <cstdlib>

using namespace lookbench;
using namespace lookbench::test;

namespace {
constexpr int kSize = 64;
constexpr double kMaxMean = 1.0, kMaxAbs = 64.0;

struct Difference {
    double mean = 0.0, maxAbs = 0.0;
};

Difference compare(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b)
{
    Difference d;
    for (size_t i = 0; i < a.size(); ++i) {
        const double e = std::abs(double(a[i]) - double(b[i]));
        d.mean += e;
        d.maxAbs = std::max(d.maxAbs, e);
    }
    d.mean /= double(std::max<size_t>(a.size(), 1));
    return d;
}

std::string goldenPath(const std::string& id)
{
    return testDataPath("thumbnails/" + id + ".png");
}

std::vector<std::uint8_t> readGolden(const std::string& path, std::string* error)
{
    auto in = OIIO::ImageInput::open(path);
    if (!in) {
        *error = path + ": missing golden (run with LOOKBENCH_UPDATE_GOLDEN=1)";
        return {};
    }
    const OIIO::ImageSpec& spec = in->spec();
    if (spec.width != kSize || spec.height != kSize || spec.nchannels != 3) {
        *error = path + ": golden is " + std::to_string(spec.width) + "x" + std::to_string(spec.height) + "x" +
                 std::to_string(spec.nchannels) + ", expected " + std::to_string(kSize) + "x" +
                 std::to_string(kSize) + "x3";
        return {};
    }
    std::vector<std::uint8_t> pixels(size_t(kSize) * kSize * 3);
    if (!in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, pixels.data())) {
        *error = path + ": " + in->geterror();
        return {};
    }
    return pixels;
}

glm::vec3 pixel(const ThumbnailImage& image, int x, int y)
{
    const size_t i = (size_t(y) * size_t(image.size) + size_t(x)) * 3;
    return {image.rgb[i], image.rgb[i + 1], image.rgb[i + 2]};
}
} // namespace

class ThumbnailsTest : public QObject {
    Q_OBJECT
    std::unique_ptr<HeadlessContext> m_context;
    std::unique_ptr<ThumbnailStudio> m_studio;
    std::vector<PresetEntry> m_presets;

private slots:
    void initTestCase()
    {
        m_context = requireContext();
        std::string error;
        m_presets = builtInPresets(&error);
        QVERIFY2(!m_presets.empty(), error.c_str());
        m_studio = ThumbnailStudio::create(&error);
        QVERIFY2(m_studio, error.c_str());
    }

    void cleanupTestCase()
    {
        m_studio.reset(); // its GL objects go while the context is still current
        m_context.reset();
    }

    void everyBuiltInPresetRendersFinite()
    {
        // The sphere's centre must differ from the rig's background somewhere: a preset that rendered
        // as nothing but background would otherwise pass.
        ThumbnailImage background;
        for (const PresetEntry& preset : m_presets) {
            std::string error;
            const auto image = m_studio->renderFile(preset.jsonPath.string(), kSize, &error);
            QVERIFY2(image, error.c_str());
            QCOMPARE(image->size, kSize);
            QCOMPARE(image->rgb.size(), size_t(kSize) * kSize * 3);
            for (float v : image->rgb)
                QVERIFY2(std::isfinite(v) && v >= 0.0f && v <= 1.0f, preset.id.c_str());
            const glm::vec3 corner = pixel(*image, 0, 0);
            const glm::vec3 centre = pixel(*image, kSize / 2, kSize / 2);
            QVERIFY2(glm::length(centre - corner) > 0.02f, preset.id.c_str());
            // Every thumbnail has the same background: the rig is fixed, not per preset.
            if (background.size == 0)
                background = *image;
            QVERIFY2(glm::length(corner - pixel(background, 0, 0)) < 1e-6f, preset.id.c_str());
        }
    }

    void thumbnailsMatchTheirGoldens()
    {
        const bool update = qEnvironmentVariableIntValue("LOOKBENCH_UPDATE_GOLDEN") == 1;
        for (const PresetEntry& preset : m_presets) {
            std::string error;
            const auto image = m_studio->renderFile(preset.jsonPath.string(), kSize, &error);
            QVERIFY2(image, error.c_str());
            const std::string path = goldenPath(preset.id);
            if (update) {
                const std::string written = writePng8(path, kSize, kSize, image->rgb.data());
                QVERIFY2(written.empty(), written.c_str());
                qInfo("updated %s", path.c_str());
                continue;
            }
            const std::vector<std::uint8_t> golden = readGolden(path, &error);
            QVERIFY2(!golden.empty(), error.c_str());
            const Difference d = compare(image->rgb8(), golden);
            qInfo("%-16s mean %.3f max %.0f (8-bit codes)", preset.id.c_str(), d.mean, d.maxAbs);
            QVERIFY2(d.mean <= kMaxMean && d.maxAbs <= kMaxAbs,
                     qPrintable(QString("%1: mean %2 max %3").arg(preset.id.c_str()).arg(d.mean).arg(d.maxAbs)));
        }
    }

    void theComparisonRejectsARoughnessChange()
    {
        if (qEnvironmentVariableIntValue("LOOKBENCH_UPDATE_GOLDEN") == 1)
            return;
        for (const char* id : {"gold", "glossy_plastic", "chrome"}) {
            const auto it = std::find_if(m_presets.begin(), m_presets.end(), [&](const auto& p) { return p.id == id; });
            QVERIFY2(it != m_presets.end(), id);
            std::string error;
            auto document = loadMaterial(it->jsonPath, &error);
            QVERIFY2(document, error.c_str());
            // Presets with an ORM map keep factor 1 (the map holds the roughness): lower the factor then.
            float& r = document->material.roughness;
            r = r >= 0.5f ? r - 0.1f : r + 0.1f;
            const auto image = m_studio->render(*document, kSize, &error);
            QVERIFY2(image, error.c_str());
            const std::vector<std::uint8_t> golden = readGolden(goldenPath(id), &error);
            QVERIFY2(!golden.empty(), error.c_str());
            const Difference d = compare(image->rgb8(), golden);
            qInfo("%s, roughness factor +-0.1 against its golden: mean %.3f max %.0f", id, d.mean, d.maxAbs);
            QVERIFY2(d.mean > kMaxMean, id);
        }
    }

    void badInputIsReportedNamingTheFile()
    {
        TempDir dir;
        MaterialDocument document;
        document.sourcePath = dir.file("broken.json");
        document.material.texture(TextureSlot::Normal).path = dir.file("no_such_normal.png");
        std::string error;
        QVERIFY(!m_studio->render(document, kSize, &error));
        QVERIFY2(error.find("broken.json") != std::string::npos, error.c_str());
        QVERIFY2(error.find("no_such_normal.png") != std::string::npos, error.c_str());

        QVERIFY(!m_studio->render(MaterialDocument{}, 4, &error));
        QVERIFY2(error.find("size 4") != std::string::npos, error.c_str());

        QVERIFY(!m_studio->renderFile(dir.file("absent.json"), kSize, &error));
        QVERIFY2(error.find("absent.json") != std::string::npos, error.c_str());

        ThumbnailRig rig;
        rig.hdri = dir.file("missing.exr");
        QVERIFY(!ThumbnailStudio::create(&error, rig));
        QVERIFY2(error.find("missing.exr") != std::string::npos, error.c_str());
    }

    void renderingIsRepeatable()
    {
        // A thumbnail must not depend on what was rendered before it (texture cache, permutations).
        const PresetEntry& first = m_presets.front();
        std::string error;
        const auto a = m_studio->renderFile(first.jsonPath.string(), kSize, &error);
        QVERIFY2(a, error.c_str());
        QVERIFY(m_studio->renderFile(m_presets.back().jsonPath.string(), kSize, &error));
        const auto b = m_studio->renderFile(first.jsonPath.string(), kSize, &error);
        QVERIFY2(b, error.c_str());
        QCOMPARE(compare(a->rgb8(), b->rgb8()).maxAbs, 0.0);
    }
};

QTEST_GUILESS_MAIN(ThumbnailsTest)
#include "test_thumbnails.moc"
