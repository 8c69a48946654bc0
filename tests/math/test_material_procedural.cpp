// Procedural preset textures: noise tiles exactly, generators are deterministic and in range, normals
// follow the height field (OpenGL +Y), files are written in the documented formats, and every
// built-in preset JSON loads with all of its textures generated.
#include "material/material_json.h"
#include "material/preset_library.h"
#include "material/procedural/noise.h"
#include "material/procedural/preset_generators.h"
#include "support/test_support.h"

#include <OpenImageIO/imageio.h>
#include <QTest>

#include <cmath>
#include <filesystem>

using namespace lookbench;
using namespace lookbench::procedural;
namespace fs = std::filesystem;

namespace {
float luminance(glm::vec3 c)
{
    return glm::dot(c, glm::vec3(0.2126f, 0.7152f, 0.0722f));
}

std::vector<float> readPixels(const std::string& path, OIIO::ImageSpec* spec)
{
    auto in = OIIO::ImageInput::open(path);
    if (!in)
        return {};
    *spec = in->spec();
    std::vector<float> pixels(size_t(spec->width) * size_t(spec->height) * size_t(spec->nchannels));
    in->read_image(0, 0, 0, spec->nchannels, OIIO::TypeDesc::FLOAT, pixels.data());
    return pixels;
}
} // namespace

class MaterialProceduralTest : public QObject {
    Q_OBJECT
private slots:
    void noiseTilesWithItsPeriod()
    {
        const glm::ivec2 period(5, 7);
        for (int i = 0; i < 200; ++i) {
            const glm::vec2 p(0.137f * float(i), 0.291f * float(i % 37));
            const glm::vec2 shifted = p + glm::vec2(period) * glm::vec2(float(i % 3), float(i % 2));
            // 1e-4: the shifted lattice coordinate loses a few float bits of the fraction.
            QVERIFY(std::abs(gradientNoise(p, period, 9) - gradientNoise(shifted, period, 9)) < 1e-4f);
            QVERIFY(std::abs(valueNoise(p, period, 9) - valueNoise(shifted, period, 9)) < 1e-4f);
            QVERIFY(std::abs(fbm(p, period, 4, 9) - fbm(shifted, period, 4, 9)) < 1e-4f);
            QVERIFY(std::abs(voronoi(p, period, 9).f1 - voronoi(shifted, period, 9).f1) < 1e-4f);
            QCOMPARE(voronoi(p, period, 9).cellId, voronoi(shifted, period, 9).cellId);
        }
    }

    void noiseIsInRange()
    {
        float lo = 1e9f, hi = -1e9f;
        for (int i = 0; i < 4096; ++i) {
            const glm::vec2 p(float(i % 64) * 0.173f, float(i / 64) * 0.219f);
            const float g = gradientNoise(p, glm::ivec2(16), 3), v = valueNoise(p, glm::ivec2(16), 3);
            QVERIFY(g >= -1.0f && g <= 1.0f);
            QVERIFY(v >= 0.0f && v <= 1.0f);
            lo = std::min(lo, g);
            hi = std::max(hi, g);
        }
        QVERIFY2(lo < -0.4f && hi > 0.4f, "gradient noise should use most of its range");
        QCOMPARE(gradientNoise(glm::vec2(3.0f, 4.0f), glm::ivec2(8), 1), 0.0f); // zero at lattice points
    }

    void generatorsAreDeterministicAndInRange()
    {
        QVERIFY(presetGeneratorNames().size() >= 10);
        for (const auto& name : presetGeneratorNames()) {
            const auto a = generatePresetTextures(name, 64), b = generatePresetTextures(name, 64);
            QVERIFY2(a && b, name.c_str());
            QVERIFY2(a->albedo == b->albedo && a->height == b->height && a->roughness == b->roughness &&
                         a->metallic == b->metallic && a->occlusion == b->occlusion,
                     name.c_str());
            QVERIFY2(a->depth > 0.0f && a->depth <= 0.25f, name.c_str());
            float hMin = 1.0f, hMax = 0.0f;
            for (size_t i = 0; i < a->height.size(); ++i) {
                for (float v : {a->height[i], a->roughness[i], a->metallic[i], a->occlusion[i], a->albedo[i].r,
                                a->albedo[i].g, a->albedo[i].b})
                    QVERIFY2(v >= 0.0f && v <= 1.0f, name.c_str());
                hMin = std::min(hMin, a->height[i]);
                hMax = std::max(hMax, a->height[i]);
                // Measured-ish ranges: dielectric albedo from charcoal (~0.02) to fresh snow (~0.9);
                // metal F0 is bright (the darkest common metal, iron/steel, is about 0.53). Texels
                // between the two (rust edges) blend both and are not checked.
                const float y = luminance(a->albedo[i]);
                if (a->metallic[i] > 0.95f)
                    QVERIFY2(y > 0.5f, (name + ": metal base colour too dark").c_str());
                else if (a->metallic[i] < 0.05f)
                    QVERIFY2(y > 0.01f && y < 0.9f, (name + ": dielectric albedo out of range").c_str());
            }
            QVERIFY2(hMax - hMin > 0.02f, (name + ": flat height map").c_str());
        }
        QVERIFY(!generatePresetTextures("no_such_preset", 64));
    }

    void goldUsesMeasuredF0()
    {
        const auto gold = generatePresetTextures("gold", 32);
        QVERIFY(gold);
        for (size_t i = 0; i < gold->albedo.size(); ++i) {
            QCOMPARE(gold->albedo[i], glm::vec3(1.0f, 0.766f, 0.336f));
            QCOMPARE(gold->metallic[i], 1.0f);
        }
    }

    void normalsFollowTheHeightField()
    {
        const int n = 64;
        const float depth = 0.02f;
        QCOMPARE(normalsFromHeight(std::vector<float>(size_t(n) * n, 0.5f), n, depth)[100], glm::vec3(0, 0, 1));
        // h = 0.5 + 0.5 sin(2 pi u): the exact normal is normalize(-depth * dh/du, 0, 1).
        std::vector<float> h(size_t(n) * n);
        for (int row = 0; row < n; ++row)
            for (int x = 0; x < n; ++x)
                h[size_t(row) * n + size_t(x)] = 0.5f + 0.5f * std::sin(6.2831853f * (float(x) + 0.5f) / float(n));
        auto normals = normalsFromHeight(h, n, depth);
        for (int x = 0; x < n; ++x) {
            const float u = (float(x) + 0.5f) / float(n);
            const float dhdu = depth * 0.5f * 6.2831853f * std::cos(6.2831853f * u);
            const glm::vec3 exact = glm::normalize(glm::vec3(-dhdu, 0.0f, 1.0f));
            // 2e-4: central differences err by (2 pi / n)^2 / 6 relative, about 1.6e-3 of the slope.
            QVERIFY(glm::length(normals[size_t(5 * n + x)] - exact) < 2e-4f);
        }
        // OpenGL convention: a slope facing the image's top (height falling toward smaller rows)
        // has a normal with +Y (green up); one facing the bottom has -Y.
        for (int row = 0; row < n; ++row)
            for (int x = 0; x < n; ++x)
                h[size_t(row) * n + size_t(x)] = 0.5f + 0.4f * std::sin(6.2831853f * float(row) / float(n));
        normals = normalsFromHeight(h, n, depth);
        QVERIFY(normals[size_t(0) * n + 3].y > 0.05f);        // h grows with the row: faces the top
        QVERIFY(normals[size_t(n / 2) * n + 3].y < -0.05f);   // h falls with the row: faces the bottom
        QVERIFY(std::abs(normals[size_t(n / 2) * n + 3].x) < 1e-6f);
    }

    void filesHaveTheDocumentedFormats()
    {
        test::TempDir dir;
        auto set = generatePresetTextures("bricks", 32);
        QVERIFY(set);
        QCOMPARE(writeTextureSet(*set, dir.path()), std::string());
        OIIO::ImageSpec spec;
        const auto albedo = readPixels(dir.file(kAlbedoFile), &spec);
        QCOMPARE(spec.nchannels, 3);
        QCOMPARE(spec.format, OIIO::TypeDesc(OIIO::TypeDesc::UINT8));
        // 0.6/255: 8-bit quantisation of the sRGB-encoded value.
        for (size_t i : {size_t(0), size_t(517), size_t(1023)})
            for (int c = 0; c < 3; ++c)
                QVERIFY(std::abs(albedo[i * 3 + size_t(c)] - encodeSrgb(set->albedo[i][c])) < 0.6f / 255.0f);
        const auto height = readPixels(dir.file(kHeightFile), &spec);
        QCOMPARE(spec.nchannels, 1);
        QCOMPARE(spec.format, OIIO::TypeDesc(OIIO::TypeDesc::UINT16));
        QVERIFY(std::abs(height[300] - set->height[300]) < 0.6f / 65535.0f);
        const auto orm = readPixels(dir.file(kOrmFile), &spec);
        QCOMPARE(spec.nchannels, 3);
        QVERIFY(std::abs(orm[300 * 3 + 1] - set->roughness[300]) < 0.6f / 255.0f); // G = roughness, raw
        const auto normal = readPixels(dir.file(kNormalFile), &spec);
        const auto exact = normalsFromHeight(set->height, set->size, set->depth);
        QVERIFY(std::abs(normal[300 * 3 + 2] - (exact[300].z * 0.5f + 0.5f)) < 0.6f / 255.0f);
        QCOMPARE(encodeSrgb(0.0f), 0.0f);
        QVERIFY(std::abs(encodeSrgb(0.5f) - 0.735357f) < 1e-5f); // IEC 61966-2-1
    }

    void everyBuiltInPresetLoadsWithItsTextures()
    {
        test::TempDir dir;
        int textured = 0, count = 0;
        for (const auto& entry : fs::directory_iterator(test::resourcePath("presets"))) {
            if (entry.path().extension() != ".json")
                continue;
            ++count;
            const std::string name = entry.path().stem().string();
            const fs::path folder = fs::path(dir.path()) / name;
            fs::create_directories(folder);
            if (auto set = generatePresetTextures(name, 16)) {
                QCOMPARE(writeTextureSet(*set, folder), std::string());
                ++textured;
            }
            fs::copy_file(entry.path(), folder / entry.path().filename());
            std::string error;
            const auto doc = loadMaterial(folder / entry.path().filename(), &error);
            QVERIFY2(doc, error.c_str());
            QVERIFY2(doc->missingTextures.empty(), (name + ": a texture is not generated").c_str());
            QVERIFY2(!doc->material.name.empty(), name.c_str());
            QVERIFY2(doc->unknownFields.contains("metadata"), (name + ": no description").c_str());
            if (auto set = generatePresetTextures(name, 16))
                QVERIFY2(std::abs(doc->material.parallaxScale - set->depth) < 1e-6f,
                         (name + ": parallaxScale differs from the depth its normal map was made with").c_str());
        }
        QVERIFY(count >= 14);
        QCOMPARE(size_t(textured), presetGeneratorNames().size());
    }

    void presetLibraryListsGeneratedFoldersOnly()
    {
        test::TempDir dir;
        for (const char* id : {"b_second", "a_first"})
            test::writeTextFile(dir.file(std::string("presets/") + id + "/" + id + ".json"), R"({"schemaVersion": 1})");
        fs::create_directories(dir.file("presets/not_a_preset"));
        test::writeTextFile(dir.file("presets/flat.json"), R"({"schemaVersion": 1})"); // source-tree layout: ignored
        qputenv("LOOKBENCH_DATA_DIR", QByteArray::fromStdString(dir.path()));
        std::string error;
        const auto presets = builtInPresets(&error);
        QCOMPARE(presets.size(), size_t(2));
        QCOMPARE(presets[0].id, std::string("a_first"));
        QCOMPARE(presets[1].jsonPath, fs::path(dir.file("presets/b_second/b_second.json")));
        fs::remove_all(dir.file("presets/a_first"));
        fs::remove_all(dir.file("presets/b_second"));
        QVERIFY(builtInPresets(&error).empty());
        QVERIFY2(error.find("no generated presets") != std::string::npos, error.c_str());
        qunsetenv("LOOKBENCH_DATA_DIR");
    }
};

QTEST_GUILESS_MAIN(MaterialProceduralTest)
#include "test_material_procedural.moc"
