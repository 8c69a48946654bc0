// A small KHR_materials_anisotropy sample built in code (AnisotropyStrengthTest-like): a metal quad
// under a point light beside the camera. The loader accepts the extension in extensionsRequired and
// maps strength and rotation through the parameter table, and the lobe is visibly on: the
// highlight, round without the extension, is stretched along the quad's tangent (+X, from its UVs)
// and turned by anisotropyRotation. The material import and export carry anisotropyTexture, and a
// model binds it.
#include "gltf/gltf_loader.h"
#include "gltf/material_gltf.h"
#include "material/material_json.h"
#include "math/constants.h"
#include "math/test_gltf_fixtures.h"
#include "render/material_gpu.h"
#include "support/headless_renderer.h"
#include "support/test_scenes.h"
#include "support/test_support.h"

#include <QTest>

using namespace lookbench;
using namespace lookbench::test;
using gltftest::json;

namespace {
constexpr int kSize = 96;

std::string writeMetalQuad(const TempDir& dir, const std::string& stem, const json* anisotropy,
                           const std::string& image = {})
{
    gltftest::Builder b;
    b.addMesh({b.primitive({-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0}, gltftest::kQuadNormals, gltftest::kQuadUvs,
                           gltftest::kQuadIndices)});
    b.doc["meshes"][0]["primitives"][0]["material"] = 0;
    b.addNode({{"mesh", 0}});
    b.addScene({0});
    json material = {{"pbrMetallicRoughness",
                      {{"baseColorFactor", {0.9, 0.9, 0.9, 1.0}}, {"metallicFactor", 1.0}, {"roughnessFactor", 0.15}}}};
    if (anisotropy) {
        material["extensions"]["KHR_materials_anisotropy"] = *anisotropy;
        b.doc["extensionsUsed"] = {"KHR_materials_anisotropy"};
        b.doc["extensionsRequired"] = {"KHR_materials_anisotropy"};
    }
    b.doc["materials"] = json::array({material});
    if (!image.empty()) { // texture 0: the image file beside the .gltf
        b.doc["images"] = json::array({{{"uri", image}}});
        b.doc["textures"] = json::array({{{"source", 0}}});
    }
    return b.write(dir.path(), stem);
}

struct Extent {
    int x = 0, y = 0; // pixels above half the peak luminance on the peak's row and column
};

Extent highlight(const HdrFrame& f)
{
    int px = 0, py = 0;
    float peak = -1.0f;
    for (int y = 0; y < f.height; ++y)
        for (int x = 0; x < f.width; ++x)
            if (luminance(f.at(x, y)) > peak) {
                peak = luminance(f.at(x, y));
                px = x;
                py = y;
            }
    const auto run = [&](int dx, int dy) {
        int n = 0;
        for (int x = px + dx, y = py + dy; x >= 0 && y >= 0 && x < f.width && y < f.height; x += dx, y += dy, ++n)
            if (luminance(f.at(x, y)) < 0.5f * peak)
                break;
        return n;
    };
    return {1 + run(1, 0) + run(-1, 0), 1 + run(0, 1) + run(0, -1)};
}
} // namespace

class GltfAnisotropyTest : public QObject {
    Q_OBJECT
    std::unique_ptr<HeadlessContext> m_context;

    Extent render(const std::string& path, std::string* key)
    {
        std::string error;
        auto model = loadGltf(path, GltfLoadOptions{}, &error);
        if (!model)
            qFatal("%s", error.c_str());
        for (const std::string& w : model->warnings)
            if (w.find("anisotropy") != std::string::npos)
                qFatal("unexpected warning: %s", w.c_str());
        *key = render::materialKey(ShaderKey{}, model->materials.at(0).material, render::MaterialTextures{}).toString();
        HeadlessRenderer gpu;
        gpu.renderer.setModel(std::make_shared<ModelData>(std::move(*model)));
        SceneDescription s = bareScene();
        s.objects.showSphere = false;
        s.objects.showModel = true;
        s.options.msaaSamples = 1;
        s.light.enabled = true;
        s.light.position = glm::vec3(0.0f, 0.0f, 4.5f); // behind the camera (z 3.2): its marker out of view
        s.light.intensity = 4.0f;
        const HdrFrame f = gpu.renderHdr(s, kSize, kSize);
        if (!f.allFinite())
            qFatal("non-finite pixels");
        return highlight(f);
    }

private slots:
    void initTestCase() { m_context = requireContext(); }

    void strengthAndRotationShow()
    {
        TempDir dir;
        const std::string plain = writeMetalQuad(dir, "plain", nullptr);
        const json along = {{"anisotropyStrength", 0.8}};
        const json turned = {{"anisotropyStrength", 0.8}, {"anisotropyRotation", 0.5 * kPi}};
        const std::string alongPath = writeMetalQuad(dir, "along", &along);
        const std::string turnedPath = writeMetalQuad(dir, "turned", &turned);
        std::string error;
        const auto model = loadGltf(turnedPath, GltfLoadOptions{}, &error);
        QVERIFY2(model, error.c_str()); // extensionsRequired no longer refuses it
        QCOMPARE(model->materials[0].material.anisotropy, 0.8f);
        QCOMPARE(model->materials[0].material.anisotropyRotation, float(0.5 * kPi));
        std::string plainKey, alongKey, turnedKey;
        const Extent p = render(plain, &plainKey), a = render(alongPath, &alongKey), t = render(turnedPath, &turnedKey);
        qInfo("quad highlight extent x by y (px): plain %d x %d, strength 0.8 %d x %d, rotated pi/2 %d x %d", p.x, p.y,
              a.x, a.y, t.x, t.y);
        QVERIFY(plainKey.find("MATERIAL_ANISOTROPY") == std::string::npos);
        QVERIFY2(alongKey.find("MATERIAL_ANISOTROPY") != std::string::npos, alongKey.c_str());
        QVERIFY(std::abs(p.x - p.y) <= 1);
        QVERIFY2(a.x >= 2 * a.y && a.x >= 2 * p.x, "stretched along the tangent");
        QVERIFY2(t.y >= 2 * t.x && t.y >= 2 * p.y, "turned by the rotation");
    }

    // A direction texture on a model is bound (no warning; what it renders: test_gltf_model_lobe_maps).
    void anisotropyTextureOnModelsIsBound()
    {
        TempDir dir;
        gltftest::writePng(dir.file("direction.png"), 2, 2, std::vector<std::uint8_t>(16, 200));
        const json withMap = {{"anisotropyStrength", 0.5}, {"anisotropyTexture", {{"index", 0}, {"texCoord", 0}}}};
        const std::string path = writeMetalQuad(dir, "mapped", &withMap, "direction.png");
        std::string error;
        const auto model = loadGltf(path, GltfLoadOptions{}, &error);
        QVERIFY2(model, error.c_str());
        for (const std::string& w : model->warnings)
            QVERIFY2(w.find("anisotropy") == std::string::npos, w.c_str());
        QCOMPARE(model->materials[0].material.anisotropy, 0.5f);
        const ModelTextureBinding& b = model->materials[0].anisotropy;
        QVERIFY(b.texture >= 0);
        QVERIFY(!model->textures.at(size_t(b.texture)).srgb); // a direction is data
    }

    // Strength, rotation and the direction map go out as KHR_materials_anisotropy and come back.
    void materialRoundTrips()
    {
        TempDir dir;
        gltftest::writePng(dir.file("direction.png"), 2, 2, std::vector<std::uint8_t>(16, 200));
        MaterialDocument doc;
        doc.material.anisotropy = 0.7f;
        doc.material.anisotropyRotation = -0.25f;
        doc.material.texture(TextureSlot::Anisotropy).path = dir.file("direction.png");
        const std::string gltf = dir.file("brushed.gltf");
        const std::string error = exportMaterialGltf(doc, gltf);
        QVERIFY2(error.empty(), error.c_str());
        const json file = json::parse(readFileBytes(gltf));
        const json& ext = file["materials"][0]["extensions"]["KHR_materials_anisotropy"];
        QCOMPARE(ext["anisotropyStrength"].get<double>(), 0.7);
        QCOMPARE(ext["anisotropyRotation"].get<double>(), -0.25);
        QVERIFY(ext["anisotropyTexture"]["index"].is_number_integer());
        QVERIFY(file["extensionsUsed"].dump().find("KHR_materials_anisotropy") != std::string::npos);
        std::string importError;
        const auto back = importGltfMaterial(gltf, 0, &importError);
        QVERIFY2(back, importError.c_str());
        QCOMPARE(back->material.anisotropy, 0.7f);
        QCOMPARE(back->material.anisotropyRotation, -0.25f);
        QVERIFY(!back->material.texture(TextureSlot::Anisotropy).empty());
        // At strength 0 glTF would scale the map to nothing: the map is not written.
        doc.material.anisotropy = 0.0f;
        const std::string off = dir.file("off.gltf");
        QVERIFY(exportMaterialGltf(doc, off).empty());
        const json offFile = json::parse(readFileBytes(off));
        // (The rotation alone still goes out: glTF allows it, and it comes back with the material.)
        QVERIFY(!offFile["materials"][0]["extensions"]["KHR_materials_anisotropy"].contains("anisotropyTexture"));
        QVERIFY(!offFile.contains("images") || offFile["images"].empty());
    }
};

QTEST_GUILESS_MAIN(GltfAnisotropyTest)
#include "test_gltf_anisotropy.moc"
