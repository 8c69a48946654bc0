// glTF files with the layered-lobe extensions (ClearCoatTest- and SheenCloth-like, built in code):
// the model loader accepts them in extensionsRequired, maps their factors through the parameter
// table, and the lobe is visibly on: the coated or sheened quad differs from the plain one where
// nothing else does; a clearcoat texture on a model shows where it is 1 only. The material import
// reads the coat's normal texture, the export writes it back.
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

using namespace lookbench;
using namespace lookbench::test;
using gltftest::json;

namespace {
constexpr int kSize = 48;

// A 2 x 2 quad facing the camera (+Z) with one material; `extension` is added to it and, when
// `required`, to extensionsRequired as ClearCoatTest does.
std::string writeQuad(const TempDir& dir, const std::string& stem, const char* extension, const json& members,
                      bool required, const std::string& image = {})
{
    gltftest::Builder b;
    b.addMesh({b.primitive({-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0}, gltftest::kQuadNormals, gltftest::kQuadUvs,
                           gltftest::kQuadIndices)});
    b.doc["meshes"][0]["primitives"][0]["material"] = 0;
    b.addNode({{"mesh", 0}});
    b.addScene({0});
    json material = {{"pbrMetallicRoughness", {{"baseColorFactor", {0.05, 0.02, 0.02, 1.0}}, {"metallicFactor", 0.0},
                                              {"roughnessFactor", 0.6}}}};
    if (extension) {
        material["extensions"][extension] = members;
        b.doc["extensionsUsed"] = {extension};
        if (required)
            b.doc["extensionsRequired"] = {extension};
    }
    b.doc["materials"] = json::array({material});
    if (!image.empty()) { // texture 0: the image file beside the .gltf
        b.doc["images"] = json::array({{{"uri", image}}});
        b.doc["textures"] = json::array({{{"source", 0}}});
    }
    return b.write(dir.path(), stem);
}

SceneDescription quadScene()
{
    SceneDescription s = bareScene();
    s.objects.showSphere = false;
    s.objects.showModel = true;
    s.options.msaaSamples = 1;
    s.environment.background = BackgroundMode::SolidColor;
    s.environment.backgroundColor = glm::vec3(0.0f);
    return s;
}
} // namespace

class GltfLobesTest : public QObject {
    Q_OBJECT
    std::unique_ptr<HeadlessContext> m_context;

    // The green of the quad's centre pixel under a constant white environment, and the key of the
    // model's material.
    std::pair<float, std::string> centre(const std::string& path)
    {
        std::string error;
        auto model = loadGltf(path, GltfLoadOptions{}, &error);
        if (!model)
            qFatal("%s", error.c_str());
        HeadlessRenderer gpu(makeConstantEnvironment(glm::vec3(1.0f)));
        const std::string key =
            render::materialKey(ShaderKey{}, model->materials.at(0).material, render::MaterialTextures{}).toString();
        gpu.renderer.setModel(std::make_shared<ModelData>(std::move(*model)));
        const HdrFrame f = gpu.renderHdr(quadScene(), kSize, kSize);
        return {f.at(kSize / 2, kSize / 2)[1], key};
    }

    HdrFrame quadFrame(const std::string& path)
    {
        std::string error;
        auto model = loadGltf(path, GltfLoadOptions{}, &error);
        if (!model)
            qFatal("%s", error.c_str());
        HeadlessRenderer gpu(makeConstantEnvironment(glm::vec3(1.0f)));
        gpu.renderer.setModel(std::make_shared<ModelData>(std::move(*model)));
        return gpu.renderHdr(quadScene(), kSize, kSize);
    }

private slots:
    void initTestCase() { m_context = requireContext(); }

    void clearcoatRequiredLoadsAndShows()
    {
        TempDir dir;
        const std::string plain = writeQuad(dir, "plain", nullptr, {}, false);
        const std::string coated = writeQuad(dir, "coated", "KHR_materials_clearcoat",
                                             {{"clearcoatFactor", 1.0}, {"clearcoatRoughnessFactor", 0.05}}, true);
        std::string error;
        const auto model = loadGltf(coated, GltfLoadOptions{}, &error);
        QVERIFY2(model, error.c_str());
        QCOMPARE(model->materials.size(), size_t(1));
        QCOMPARE(model->materials[0].material.clearcoat, 1.0f);
        QCOMPARE(model->materials[0].material.clearcoatRoughness, 0.05f);
        for (const std::string& w : model->warnings)
            QVERIFY2(w.find("clearcoat") == std::string::npos, w.c_str());
        const auto [p, plainKey] = centre(plain);
        const auto [c, coatKey] = centre(coated);
        qInfo("quad centre green: base layer %.4f, coated %.4f (%s)", double(p), double(c), coatKey.c_str());
        // Head on, the coat reflects F0 = 0.04 of the white environment and dims the dark base by
        // 4 %: +0.038 (measured), far above the frame's half-float rounding.
        QVERIFY2(c > p + 0.02f, qPrintable(QString("%1 vs %2").arg(c).arg(p)));
        QVERIFY(coatKey.find("MATERIAL_CLEARCOAT") != std::string::npos);
        QVERIFY(plainKey.find("MATERIAL_CLEARCOAT") == std::string::npos);
    }

    void sheenClothLoadsAndShows()
    {
        TempDir dir;
        const std::string plain = writeQuad(dir, "plain", nullptr, {}, false);
        const std::string cloth = writeQuad(dir, "cloth", "KHR_materials_sheen",
                                            {{"sheenColorFactor", {1.0, 1.0, 1.0}}, {"sheenRoughnessFactor", 1.0}}, true);
        const auto [p, plainKey] = centre(plain);
        const auto [s, sheenKey] = centre(cloth);
        qInfo("quad centre green: plain %.4f, sheen %.4f (%s)", double(p), double(s), sheenKey.c_str());
        // Head on, a sheen of roughness 1 reflects its albedo E(1, 1) = 0.14 of the white light.
        QVERIFY2(s > p + 0.05f, qPrintable(QString("%1 vs %2").arg(s).arg(p)));
        QVERIFY(sheenKey.find("MATERIAL_SHEEN") != std::string::npos);
    }

    void specularRequiredLoads()
    {
        TempDir dir;
        const std::string path = writeQuad(dir, "spec", "KHR_materials_specular",
                                           {{"specularFactor", 0.25}, {"specularColorFactor", {1.0, 0.5, 0.5}}}, true);
        std::string error;
        const auto model = loadGltf(path, GltfLoadOptions{}, &error);
        QVERIFY2(model, error.c_str());
        QCOMPARE(model->materials[0].material.specular, 0.25f);
        QCOMPARE(model->materials[0].material.specularColor, glm::vec3(1.0f, 0.5f, 0.5f));
    }

    // A model's clearcoatTexture multiplies its factor (R): a texture of R = 0 on the quad's left half
    // and 1 on its right renders the left like the uncoated quad and the right like the coated one.
    void clearcoatTextureOnModelRenders()
    {
        TempDir dir;
        std::vector<std::uint8_t> halves;
        for (int y = 0; y < 16; ++y)
            for (int x = 0; x < 16; ++x)
                halves.insert(halves.end(), {std::uint8_t(x < 8 ? 0 : 255), std::uint8_t(x < 8 ? 255 : 0), 0, 255});
        gltftest::writePng(dir.file("coat.png"), 16, 16, halves);
        const json coat = {{"clearcoatFactor", 1.0}, {"clearcoatRoughnessFactor", 0.05}};
        json textured = coat;
        textured["clearcoatTexture"] = {{"index", 0}};
        const std::string plain = writeQuad(dir, "plain", nullptr, {}, false);
        const std::string coated = writeQuad(dir, "coated", "KHR_materials_clearcoat", coat, true);
        const std::string half = writeQuad(dir, "half", "KHR_materials_clearcoat", textured, true, "coat.png");
        std::string error;
        const auto model = loadGltf(half, GltfLoadOptions{}, &error);
        QVERIFY2(model, error.c_str());
        QVERIFY(model->materials[0].clearcoat.texture >= 0);
        for (const std::string& w : model->warnings)
            QVERIFY2(w.find("clearcoat") == std::string::npos, w.c_str());
        const HdrFrame p = quadFrame(plain), c = quadFrame(coated), h = quadFrame(half);
        // The quad spans the middle of the frame; sample a quarter in from each side, on the centre row.
        const int y = kSize / 2, left = kSize / 2 - kSize / 8, right = kSize / 2 + kSize / 8;
        qInfo("left green: plain %.4f coated %.4f textured %.4f; right: plain %.4f coated %.4f textured %.4f",
              double(p.at(left, y)[1]), double(c.at(left, y)[1]), double(h.at(left, y)[1]), double(p.at(right, y)[1]),
              double(c.at(right, y)[1]), double(h.at(right, y)[1]));
        QVERIFY(c.at(left, y)[1] > p.at(left, y)[1] + 0.02f); // the coat shows at all
        QVERIFY(nearScaled(h.at(left, y), p.at(left, y), 2e-3f));
        QVERIFY(nearScaled(h.at(right, y), c.at(right, y), 2e-3f));
    }

    // The coat's own normal map goes out as clearcoatNormalTexture and comes back into its slot.
    void clearcoatNormalTextureRoundTrips()
    {
        TempDir dir;
        gltftest::writePng(dir.file("coat_n.png"), 2, 2, std::vector<std::uint8_t>(16, 128));
        MaterialDocument doc;
        doc.material.clearcoat = 0.8f;
        doc.material.texture(TextureSlot::ClearcoatNormal).path = dir.file("coat_n.png");
        const std::string gltf = dir.file("coat.gltf");
        const std::string error = exportMaterialGltf(doc, gltf);
        QVERIFY2(error.empty(), error.c_str());
        const json file = json::parse(readFileBytes(gltf));
        const json& coat = file["materials"][0]["extensions"]["KHR_materials_clearcoat"];
        QCOMPARE(coat["clearcoatFactor"].get<double>(), 0.8);
        QVERIFY(coat["clearcoatNormalTexture"]["index"].is_number_integer());
        std::string importError;
        const auto back = importGltfMaterial(gltf, 0, &importError);
        QVERIFY2(back, importError.c_str());
        QCOMPARE(back->material.clearcoat, 0.8f);
        QVERIFY(!back->material.texture(TextureSlot::ClearcoatNormal).empty());
    }
};

QTEST_GUILESS_MAIN(GltfLobesTest)
#include "test_gltf_lobes.moc"
