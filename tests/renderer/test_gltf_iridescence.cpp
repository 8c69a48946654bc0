// A small KHR_materials_iridescence sample built in code (IridescenceMetallicSpheres-like): a grey
// metal quad facing the camera in a constant white environment. The loader accepts the extension in
// extensionsRequired and maps the factor, film IOR and thickness range, and the lobe is visibly on:
// without the film every quad pixel is grey, with it the reflection is tinted (counted in pixels, and
// a change of the thickness maximum moves the tint); a factor map tints only where it is 1. The material import and export carry the
// factor, IOR, range and both textures; out-of-range and non-numeric thicknesses are reported.
#include "gltf/gltf_loader.h"
#include "gltf/material_gltf.h"
#include "material/material_json.h"
#include "math/test_gltf_fixtures.h"
#include "render/material_gpu.h"
#include "support/headless_renderer.h"
#include "support/test_environments.h"
#include "support/test_scenes.h"
#include "support/test_support.h"

#include <QTest>

#include <algorithm>

using namespace lookbench;
using namespace lookbench::test;
using gltftest::json;

namespace {
constexpr int kSize = 64;

// Texture 0, when `image` is given, is that file beside the .gltf, clamped to its edges.
std::string writeMetalQuad(const TempDir& dir, const std::string& stem, const json* iridescence,
                           const std::string& image = {})
{
    gltftest::Builder b;
    b.addMesh({b.primitive({-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0}, gltftest::kQuadNormals, gltftest::kQuadUvs,
                           gltftest::kQuadIndices)});
    b.doc["meshes"][0]["primitives"][0]["material"] = 0;
    b.addNode({{"mesh", 0}});
    b.addScene({0});
    json material = {{"pbrMetallicRoughness",
                      {{"baseColorFactor", {0.8, 0.8, 0.8, 1.0}}, {"metallicFactor", 1.0}, {"roughnessFactor", 0.2}}}};
    if (iridescence) {
        material["extensions"]["KHR_materials_iridescence"] = *iridescence;
        b.doc["extensionsUsed"] = {"KHR_materials_iridescence"};
        b.doc["extensionsRequired"] = {"KHR_materials_iridescence"};
    }
    b.doc["materials"] = json::array({material});
    if (!image.empty()) {
        b.doc["images"] = json::array({{{"uri", image}}});
        b.doc["textures"] = json::array({{{"source", 0}, {"sampler", 0}}});
        b.doc["samplers"] = json::array({{{"wrapS", 33071}, {"wrapT", 33071}}}); // GL_CLAMP_TO_EDGE
    }
    return b.write(dir.path(), stem);
}

// A 16 x 16 RGBA image in `dir`: `left` on u < 0.5, `right` on u >= 0.5.
void writeHalves(const TempDir& dir, const std::string& name, glm::u8vec3 left, glm::u8vec3 right)
{
    gltftest::writeHalves(dir.file(name), left, right);
}

// Each pixel's chromaticity (r, b over the sum); the sky around the quad is white like the environment.
glm::vec2 chromaticity(const glm::vec3& c)
{
    const float sum = std::max(c.r + c.g + c.b, 1e-6f);
    return {c.r / sum, c.b / sum};
}

// Pixels whose chromaticity differs from `reference`'s by more than 0.02 (an 8-bit grey's rounding is
// far below it), and the largest difference.
int tintedPixels(const HdrFrame& f, const HdrFrame& reference, float* largest)
{
    int n = 0;
    *largest = 0.0f;
    for (int y = 0; y < f.height; ++y)
        for (int x = 0; x < f.width; ++x) {
            const float d = glm::length(chromaticity(f.at(x, y)) - chromaticity(reference.at(x, y)));
            *largest = std::max(*largest, d);
            n += d > 0.02f;
        }
    return n;
}

// Tinted pixels (as tintedPixels) in columns [x0, x1).
int tintedColumns(const HdrFrame& f, const HdrFrame& reference, int x0, int x1)
{
    int n = 0;
    for (int y = 0; y < f.height; ++y)
        for (int x = x0; x < x1; ++x)
            n += glm::length(chromaticity(f.at(x, y)) - chromaticity(reference.at(x, y))) > 0.02f;
    return n;
}
} // namespace

class GltfIridescenceTest : public QObject {
    Q_OBJECT
    std::unique_ptr<HeadlessContext> m_context;

    HdrFrame render(const std::string& path, std::string* key)
    {
        std::string error;
        auto model = loadGltf(path, GltfLoadOptions{}, &error);
        if (!model)
            qFatal("%s", error.c_str());
        for (const std::string& w : model->warnings)
            qFatal("unexpected warning: %s", w.c_str());
        *key = render::materialKey(ShaderKey{}, model->materials.at(0).material, render::MaterialTextures{}).toString();
        HeadlessRenderer gpu(makeConstantEnvironment(glm::vec3(1.0f)));
        gpu.renderer.setModel(std::make_shared<ModelData>(std::move(*model)));
        SceneDescription s = bareScene();
        s.objects.showSphere = false;
        s.objects.showModel = true;
        s.options.msaaSamples = 1;
        const HdrFrame f = gpu.renderHdr(s, kSize, kSize);
        if (!f.allFinite())
            qFatal("non-finite pixels");
        return f;
    }

private slots:
    void initTestCase() { m_context = requireContext(); }

    void filmTintsTheReflection()
    {
        TempDir dir;
        const json off = {{"iridescenceFactor", 0.0}};
        const json on = {{"iridescenceFactor", 1.0}, {"iridescenceIor", 1.3}, {"iridescenceThicknessMaximum", 400.0}};
        const json thicker = {{"iridescenceFactor", 1.0}, {"iridescenceIor", 1.3}, {"iridescenceThicknessMaximum", 700.0}};
        const std::string plainPath = writeMetalQuad(dir, "plain", nullptr);
        const std::string offPath = writeMetalQuad(dir, "off", &off);
        const std::string onPath = writeMetalQuad(dir, "on", &on);
        const std::string thickerPath = writeMetalQuad(dir, "thicker", &thicker);
        std::string error;
        const auto model = loadGltf(thickerPath, GltfLoadOptions{}, &error);
        QVERIFY2(model, error.c_str()); // extensionsRequired no longer refuses it
        QCOMPARE(model->materials[0].material.iridescence, 1.0f);
        QCOMPARE(model->materials[0].material.iridescenceIor, 1.3f);
        QCOMPARE(model->materials[0].material.iridescenceThickness, glm::vec2(100.0f, 700.0f));
        std::string plainKey, offKey, onKey, thickerKey;
        const HdrFrame plain = render(plainPath, &plainKey), zero = render(offPath, &offKey);
        const HdrFrame film = render(onPath, &onKey), thick = render(thickerPath, &thickerKey);
        float zeroLargest = 0.0f, filmLargest = 0.0f, thickLargest = 0.0f;
        const int zeroTinted = tintedPixels(zero, plain, &zeroLargest);
        const int filmTinted = tintedPixels(film, plain, &filmLargest);
        const int movedTint = tintedPixels(thick, film, &thickLargest);
        const glm::vec3 centre = film.centre(), centreThick = thick.centre();
        qInfo("tinted pixels against no extension: factor 0 %d (largest %.4f), factor 1 at 400 nm %d (largest %.3f); "
              "700 nm against 400 nm %d (largest %.3f); centre 400 nm (%.3f %.3f %.3f), 700 nm (%.3f %.3f %.3f)",
              zeroTinted, double(zeroLargest), filmTinted, double(filmLargest), movedTint, double(thickLargest),
              double(centre.r), double(centre.g), double(centre.b), double(centreThick.r), double(centreThick.g),
              double(centreThick.b));
        QVERIFY(plainKey.find("MATERIAL_IRIDESCENCE") == std::string::npos);
        QCOMPARE(offKey, plainKey); // factor 0: the plain program
        QVERIFY2(onKey.find("MATERIAL_IRIDESCENCE") != std::string::npos, onKey.c_str());
        QCOMPARE(zeroTinted, 0);
        // The quad covers about a third of the frame (kSize^2 / 3 px): most of it must be tinted.
        QVERIFY2(filmTinted > kSize * kSize / 5, qPrintable(QString::number(filmTinted)));
        QVERIFY2(movedTint > kSize * kSize / 5, qPrintable(QString::number(movedTint)));
    }

    // The film's factor map on a model: R = 0 on the quad's left half, 1 on its right. The left half
    // renders as without the film, the right one tinted (columns within 4 px of the seam, where the
    // halves' texels blend, left out).
    void factorMapOnAModelTintsOneHalf()
    {
        TempDir dir;
        writeHalves(dir, "factor.png", {0, 0, 0}, {255, 255, 255});
        const json mapped = {{"iridescenceFactor", 1.0},
                             {"iridescenceIor", 1.3},
                             {"iridescenceThicknessMaximum", 400.0},
                             {"iridescenceTexture", {{"index", 0}}}};
        const std::string plainPath = writeMetalQuad(dir, "plain", nullptr);
        const std::string mappedPath = writeMetalQuad(dir, "mapped", &mapped, "factor.png");
        std::string error;
        const auto model = loadGltf(mappedPath, GltfLoadOptions{}, &error);
        QVERIFY2(model, error.c_str());
        QCOMPARE(model->materials[0].iridescence.texture, 0);
        std::string plainKey, mappedKey;
        const HdrFrame plain = render(plainPath, &plainKey), film = render(mappedPath, &mappedKey);
        const int left = tintedColumns(film, plain, 0, kSize / 2 - 4);
        const int right = tintedColumns(film, plain, kSize / 2 + 4, kSize);
        qInfo("tinted pixels with a 0 | 1 factor map: left %d, right %d", left, right);
        QCOMPARE(left, 0);
        QVERIFY2(right > kSize * kSize / 16, qPrintable(QString::number(right)));
    }

    // A thickness outside [0, 1e5] or not a number is reported and replaced; the maps are bound.
    void texturesAndBadThicknessesAreReported()
    {
        TempDir dir;
        writeHalves(dir, "film.png", {128, 128, 128}, {128, 128, 128});
        const json withMaps = {{"iridescenceFactor", 0.5},
                               {"iridescenceTexture", {{"index", 0}}},
                               {"iridescenceThicknessTexture", {{"index", 0}}},
                               {"iridescenceThicknessMinimum", -20.0},
                               {"iridescenceThicknessMaximum", "thick"}};
        const std::string path = writeMetalQuad(dir, "mapped", &withMaps, "film.png");
        std::string error;
        const auto model = loadGltf(path, GltfLoadOptions{}, &error);
        QVERIFY2(model, error.c_str());
        const auto reported = [&](const std::string& text) {
            return std::any_of(model->warnings.begin(), model->warnings.end(),
                               [&](const std::string& w) { return w.find(text) != std::string::npos; });
        };
        QVERIFY(!reported("not supported"));
        QCOMPARE(model->materials[0].iridescence.texture, 0);
        QCOMPARE(model->materials[0].iridescenceThickness.texture, 0);
        QVERIFY(reported("material 0: iridescenceThicknessMinimum -20 is outside [0, 100000]; 0 used"));
        QVERIFY(reported("material 0: iridescenceThicknessMaximum is not a finite number; 400 used"));
        QCOMPARE(model->materials[0].material.iridescence, 0.5f);
        QCOMPARE(model->materials[0].material.iridescenceThickness, glm::vec2(0.0f, 400.0f));
    }

    // Factor, IOR, the range and both maps go out as KHR_materials_iridescence and come back.
    void materialRoundTrips()
    {
        TempDir dir;
        gltftest::writePng(dir.file("film.png"), 2, 2, std::vector<std::uint8_t>(16, 200));
        gltftest::writePng(dir.file("thickness.png"), 2, 2, std::vector<std::uint8_t>(16, 90));
        MaterialDocument doc;
        doc.material.iridescence = 0.75f;
        doc.material.iridescenceIor = 1.45f;
        doc.material.iridescenceThickness = glm::vec2(150.0f, 620.0f);
        doc.material.texture(TextureSlot::Iridescence).path = dir.file("film.png");
        doc.material.texture(TextureSlot::IridescenceThickness).path = dir.file("thickness.png");
        const std::string gltf = dir.file("film.gltf");
        const std::string error = exportMaterialGltf(doc, gltf);
        QVERIFY2(error.empty(), error.c_str());
        const json file = json::parse(readFileBytes(gltf));
        const json& ext = file["materials"][0]["extensions"]["KHR_materials_iridescence"];
        QCOMPARE(ext["iridescenceFactor"].get<double>(), 0.75);
        QCOMPARE(ext["iridescenceIor"].get<double>(), 1.45);
        QCOMPARE(ext["iridescenceThicknessMinimum"].get<double>(), 150.0);
        QCOMPARE(ext["iridescenceThicknessMaximum"].get<double>(), 620.0);
        QVERIFY(ext["iridescenceTexture"]["index"].is_number_integer());
        QVERIFY(ext["iridescenceThicknessTexture"]["index"].is_number_integer());
        QVERIFY(file["extensionsUsed"].dump().find("KHR_materials_iridescence") != std::string::npos);
        std::string importError;
        const auto back = importGltfMaterial(gltf, 0, &importError);
        QVERIFY2(back, importError.c_str());
        QCOMPARE(back->material.iridescence, 0.75f);
        QCOMPARE(back->material.iridescenceIor, 1.45f);
        QCOMPARE(back->material.iridescenceThickness, glm::vec2(150.0f, 620.0f));
        QVERIFY(!back->material.texture(TextureSlot::Iridescence).empty());
        QVERIFY(!back->material.texture(TextureSlot::IridescenceThickness).empty());
        // glTF's defaults are left out; at factor 0 the maps would mean nothing and are not written.
        doc.material.iridescence = 0.0f;
        doc.material.iridescenceIor = 1.3f;
        doc.material.iridescenceThickness = glm::vec2(100.0f, 400.0f);
        const std::string off = dir.file("off.gltf");
        QVERIFY(exportMaterialGltf(doc, off).empty());
        const json offFile = json::parse(readFileBytes(off));
        QVERIFY(!offFile["materials"][0].contains("extensions") ||
                !offFile["materials"][0]["extensions"].contains("KHR_materials_iridescence"));
        QVERIFY(!offFile.contains("images") || offFile["images"].empty());
    }
};

QTEST_GUILESS_MAIN(GltfIridescenceTest)
#include "test_gltf_iridescence.moc"
