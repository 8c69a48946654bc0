// glTF export (a sphere carrying the material) and import of a glTF material: factors and texture
// paths survive a round trip; DirectX normals are flipped for glTF; separate occlusion maps and
// embedded images become files; bad files and indices are refused with the reason.
#include "gltf/material_gltf.h"
#include "support/test_support.h"

#include <OpenImageIO/imageio.h>
#include <QTest>

#include <filesystem>
#include <sstream>

using namespace lookbench;
namespace fs = std::filesystem;
using nlohmann::json;

namespace {


// A size x size RGB 8-bit PNG of one colour.
void writePng(const fs::path& path, glm::vec3 rgb, int size = 4)
{
    std::vector<unsigned char> pixels(size_t(size) * size_t(size) * 3);
    for (size_t i = 0; i < pixels.size(); ++i)
        pixels[i] = (unsigned char)std::lround(rgb[int(i % 3)] * 255.0f);
    auto out = OIIO::ImageOutput::create(path.string());
    out->open(path.string(), OIIO::ImageSpec(size, size, 3, OIIO::TypeDesc::UINT8));
    out->write_image(OIIO::TypeDesc::UINT8, pixels.data());
    out->close();
}

glm::vec3 firstPixel(const fs::path& path)
{
    auto in = OIIO::ImageInput::open(path.string());
    if (!in)
        return glm::vec3(-1.0f);
    const auto& spec = in->spec();
    std::vector<float> pixels(size_t(spec.width) * size_t(spec.height) * size_t(spec.nchannels));
    in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, pixels.data());
    return {pixels[0], pixels[1], pixels[2]};
}

std::string base64(const std::string& bytes)
{
    static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    for (size_t i = 0; i < bytes.size(); i += 3) {
        const unsigned n = (unsigned char)bytes[i] << 16 | (i + 1 < bytes.size() ? (unsigned char)bytes[i + 1] << 8 : 0) |
                           (i + 2 < bytes.size() ? (unsigned char)bytes[i + 2] : 0);
        out += table[(n >> 18) & 63];
        out += table[(n >> 12) & 63];
        out += i + 1 < bytes.size() ? table[(n >> 6) & 63] : '=';
        out += i + 2 < bytes.size() ? table[n & 63] : '=';
    }
    return out;
}

constexpr float kFloatTolerance = 1e-6f; // factors go through a double in the glTF JSON and back

} // namespace

class MaterialGltfTest : public QObject {
    Q_OBJECT
private slots:
    void exportImportRoundTrip()
    {
        test::TempDir dir;
        MaterialDocument doc;
        Material& m = doc.material;
        m.name = "Round trip";
        m.baseColor = {0.9f, 0.5f, 0.1f};
        m.metallic = 0.75f;
        m.roughness = 0.35f;
        m.aoStrength = 0.6f;
        m.normalStrength = 1.5f;
        m.parallaxScale = 0.04f;
        m.parallaxMinSteps = 6;
        m.parallaxMaxSteps = 40;
        m.parallaxShadows = true;
        m.emissiveColor = {0.2f, 0.4f, 0.8f};
        m.emissiveStrength = 5.0f;
        m.ior = 1.33f;
        m.transmission = 0.25f;
        m.uvTiling = {2.0f, 3.0f};
        m.uvOffset = {0.5f, 0.25f};
        const TextureSlot usedSlots[] = {TextureSlot::BaseColor, TextureSlot::Orm, TextureSlot::Normal, TextureSlot::Height,
                                     TextureSlot::Emissive};
        for (TextureSlot s : usedSlots) {
            m.texture(s).path = dir.file(std::string("src_") + textureSlotName(s) + ".png");
            writePng(m.texture(s).path, glm::vec3(0.1f * float(int(s) + 1), 0.5f, 0.25f));
        }
        const std::string gltf = dir.file("out/sphere.gltf");
        QCOMPARE(exportMaterialGltf(doc, gltf), std::string());
        QVERIFY(fs::is_regular_file(dir.file("out/sphere.bin")));

        const json j = json::parse(test::readFileBytes(fs::path(gltf).string()));
        QVERIFY(j["asset"]["version"] == "2.0");
        const json& position = j["accessors"][size_t(j["meshes"][0]["primitives"][0]["attributes"]["POSITION"])];
        QVERIFY(position["count"] == 65 * 33); // (segments + 1) x (rings + 1) of the 64 x 32 sphere
        QVERIFY(position["max"][1].get<double>() > 0.999);
        for (const char* ext : {"KHR_materials_emissive_strength", "KHR_materials_ior", "KHR_materials_transmission",
                                "KHR_texture_transform"})
            QVERIFY2(std::find(j["extensionsUsed"].begin(), j["extensionsUsed"].end(), ext) != j["extensionsUsed"].end(), ext);
        // One ORM image serves occlusion and metallicRoughness, as the channel layouts agree.
        QVERIFY(j["materials"][0]["occlusionTexture"]["index"] == j["materials"][0]["pbrMetallicRoughness"]["metallicRoughnessTexture"]["index"]);

        std::string error;
        const auto names = gltfMaterialNames(gltf, &error);
        QVERIFY2(names, error.c_str());
        QCOMPARE(*names, std::vector<std::string>{"Round trip"});
        const auto back = importGltfMaterial(gltf, 0, &error);
        QVERIFY2(back, error.c_str());
        const Material& r = back->material;
        QCOMPARE(r.name, m.name);
        QVERIFY(glm::all(glm::lessThan(glm::abs(r.baseColor - m.baseColor), glm::vec3(kFloatTolerance))));
        QVERIFY(glm::all(glm::lessThan(glm::abs(r.emissiveColor - m.emissiveColor), glm::vec3(kFloatTolerance))));
        for (auto [a, b] : {std::pair{r.metallic, m.metallic}, {r.roughness, m.roughness}, {r.aoStrength, m.aoStrength},
                            {r.normalStrength, m.normalStrength}, {r.parallaxScale, m.parallaxScale},
                            {r.emissiveStrength, m.emissiveStrength}, {r.ior, m.ior}, {r.transmission, m.transmission}})
            QVERIFY(std::abs(a - b) < kFloatTolerance);
        QCOMPARE(r.uvTiling, m.uvTiling);
        QCOMPARE(r.uvOffset, m.uvOffset);
        QCOMPARE(r.parallaxMinSteps, 6);
        QCOMPARE(r.parallaxMaxSteps, 40);
        QVERIFY(r.parallaxShadows);
        for (TextureSlot s : usedSlots) {
            const std::string expected = dir.file(std::string("out/sphere_") + textureSlotName(s) + ".png");
            QCOMPARE(r.texture(s).path, expected);
            QCOMPARE(test::readFileBytes(fs::path(expected).string()), test::readFileBytes(fs::path(m.texture(s).path).string())); // copied byte for byte
        }
        QCOMPARE(r.texture(TextureSlot::BaseColor).colorSpace, TextureColorSpace::Srgb);
        QCOMPARE(r.texture(TextureSlot::Orm).colorSpace, TextureColorSpace::Raw);
        QVERIFY(back->missingTextures.empty());
    }

    // Both normal maps, the base's and the coat's: glTF's are OpenGL-convention, and the coat's
    // carries the normal strength as its scale.
    void directXNormalIsFlippedForGltf()
    {
        test::TempDir dir;
        MaterialDocument doc;
        doc.material.normalConvention = NormalConvention::DirectX;
        doc.material.normalStrength = 0.5f;
        doc.material.clearcoat = 1.0f;
        doc.material.texture(TextureSlot::Normal).path = dir.file("n.png");
        doc.material.texture(TextureSlot::ClearcoatNormal).path = dir.file("n.png");
        writePng(dir.file("n.png"), glm::vec3(0.6f, 0.2f, 1.0f));
        QCOMPARE(exportMaterialGltf(doc, dir.file("dx.gltf")), std::string());
        for (const char* file : {"dx_normal.png", "dx_clearcoatNormal.png"}) {
            const glm::vec3 exported = firstPixel(dir.file(file));
            // 1/255: one 8-bit step of rounding.
            QVERIFY2(std::abs(exported.r - 0.6f) < 1.0f / 255.0f, file);
            QVERIFY2(std::abs(exported.g - 0.8f) < 1.0f / 255.0f, file);
            QVERIFY2(std::abs(exported.b - 1.0f) < 1.0f / 255.0f, file);
        }
        const json gltf = json::parse(test::readFileBytes(dir.file("dx.gltf")));
        const json& coat = gltf["materials"][0]["extensions"]["KHR_materials_clearcoat"]["clearcoatNormalTexture"];
        QCOMPARE(coat.value("scale", 1.0), 0.5);
    }

    void separateOcclusionIsMergedIntoOrm()
    {
        test::TempDir dir;
        writePng(dir.file("ao.png"), glm::vec3(0.4f, 0.9f, 0.9f));
        writePng(dir.file("mr.png"), glm::vec3(0.0f, 0.7f, 0.2f));
        writePng(dir.file("my colour.png"), glm::vec3(1.0f));
        const json gltf = {
            {"asset", {{"version", "2.0"}}},
            {"images", {{{"uri", "ao.png"}}, {{"uri", "mr.png"}}, {{"uri", "my%20colour.png"}}}},
            {"textures", {{{"source", 0}}, {{"source", 1}}, {{"source", 2}}}},
            {"materials",
             {{{"name", "two maps"},
               {"occlusionTexture", {{"index", 0}, {"strength", 0.5}}},
               {"pbrMetallicRoughness", {{"metallicRoughnessTexture", {{"index", 1}}}, {"baseColorTexture", {{"index", 2}}}}}}}}};
        test::writeTextFile(dir.file("two.gltf"), gltf.dump());
        std::string error;
        const auto doc = importGltfMaterial(dir.file("two.gltf"), 0, &error, dir.file("extracted"));
        QVERIFY2(doc, error.c_str());
        QCOMPARE(doc->material.texture(TextureSlot::BaseColor).path, dir.file("my colour.png")); // %20 decoded
        QCOMPARE(doc->material.texture(TextureSlot::Orm).path, dir.file("extracted/two_orm.png"));
        const glm::vec3 orm = firstPixel(dir.file("extracted/two_orm.png"));
        QVERIFY(glm::all(glm::lessThan(glm::abs(orm - glm::vec3(0.4f, 0.7f, 0.2f)), glm::vec3(1.0f / 255.0f))));
        QCOMPARE(doc->material.aoStrength, 0.5f);
        QCOMPARE(doc->material.metallic, 1.0f); // glTF's default factors
        QCOMPARE(doc->material.roughness, 1.0f);
    }

    void embeddedImageIsExtracted()
    {
        test::TempDir dir;
        writePng(dir.file("src.png"), glm::vec3(0.2f, 0.4f, 0.6f));
        const std::string png = test::readFileBytes(dir.file("src.png"));
        const json gltf = {{"asset", {{"version", "2.0"}}},
                           {"images", {{{"uri", "data:image/png;base64," + base64(png)}, {"mimeType", "image/png"}}}},
                           {"textures", {{{"source", 0}}}},
                           {"materials", {{{"emissiveTexture", {{"index", 0}}}, {"emissiveFactor", {1, 1, 1}}}}}};
        test::writeTextFile(dir.file("embedded.gltf"), gltf.dump());
        std::string error;
        const auto doc = importGltfMaterial(dir.file("embedded.gltf"), 0, &error);
        QVERIFY2(doc, error.c_str());
        const std::string extracted = dir.file("embedded_textures/embedded_emissive.png");
        QCOMPARE(doc->material.texture(TextureSlot::Emissive).path, extracted);
        QCOMPARE(test::readFileBytes(fs::path(extracted).string()), png);
        QCOMPARE(doc->material.name, std::string("embedded 0")); // unnamed: file stem and index
        QCOMPARE(doc->material.emissiveColor, glm::vec3(1.0f));
    }

    void gltfMaterialBecomesAPresetFolder()
    {
        test::TempDir dir;
        writePng(dir.file("src.png"), glm::vec3(0.2f, 0.4f, 0.6f));
        const std::string png = test::readFileBytes(dir.file("src.png"));
        const json gltf = {{"asset", {{"version", "2.0"}}},
                           {"images", {{{"uri", "data:image/png;base64," + base64(png)}, {"mimeType", "image/png"}}}},
                           {"textures", {{{"source", 0}}}},
                           {"materials", {{{"name", "Imported"}, {"pbrMetallicRoughness",
                                            {{"baseColorTexture", {{"index", 0}}}, {"roughnessFactor", 0.25}}}}}}};
        test::writeTextFile(dir.file("model.gltf"), gltf.dump());
        QCOMPARE(importGltfMaterialAsPreset(dir.file("model.gltf"), 0, dir.file("preset")), std::string());
        std::string error;
        const auto preset = loadMaterial(dir.file("preset/material.json"), &error);
        QVERIFY2(preset, error.c_str());
        QCOMPARE(preset->material.name, std::string("Imported"));
        QCOMPARE(preset->material.roughness, 0.25f);
        QCOMPARE(preset->material.texture(TextureSlot::BaseColor).path, dir.file("preset/textures/baseColor.png"));
        QCOMPARE(test::readFileBytes(dir.file("preset/textures/baseColor.png")), png);
        QVERIFY(!fs::exists(dir.file("preset/.gltf-import"))); // scratch extraction removed
        QVERIFY(importGltfMaterialAsPreset(dir.file("model.gltf"), 1, dir.file("p2")).find("materials[1]") != std::string::npos);
    }

    void badInputIsRefused()
    {
        test::TempDir dir;
        std::string error;
        QVERIFY(!importGltfMaterial(dir.file("none.gltf"), 0, &error));
        QCOMPARE(error, dir.file("none.gltf") + ": file not found");
        test::writeTextFile(dir.file("broken.gltf"), "{ not json");
        QVERIFY(!importGltfMaterial(dir.file("broken.gltf"), 0, &error));
        QVERIFY2(error.find(dir.file("broken.gltf") + ": not a readable glTF file: ") == 0, error.c_str());
        test::writeTextFile(dir.file("one.gltf"), R"({"asset": {"version": "2.0"}, "materials": [{"name": "only"}]})");
        QVERIFY(!importGltfMaterial(dir.file("one.gltf"), 3, &error));
        QCOMPARE(error, dir.file("one.gltf") + ": materials[3]: no such material (the file has 1)");
        // A transform of the wrong type is a bad file, not a crash; a stray '%' in a URI stays literal.
        const json odd = {{"asset", {{"version", "2.0"}}},
                          {"images", {{{"uri", "100%zz.png"}}}},
                          {"textures", {{{"source", 0}}}},
                          {"materials", {{{"pbrMetallicRoughness",
                                           {{"baseColorTexture",
                                             {{"index", 0}, {"extensions", {{"KHR_texture_transform", {{"scale", "big"}}}}}}}}}}}}};
        test::writeTextFile(dir.file("odd.gltf"), odd.dump());
        QVERIFY(!importGltfMaterial(dir.file("odd.gltf"), 0, &error));
        QVERIFY2(error.find(dir.file("odd.gltf") + ": malformed material extension or extras: ") == 0, error.c_str());
        test::writeTextFile(dir.file("percent.gltf"),
                            R"({"asset": {"version": "2.0"}, "images": [{"uri": "100%zz.png"}], "textures": [{"source": 0}],
                  "materials": [{"emissiveTexture": {"index": 0}}]})");
        const auto percent = importGltfMaterial(dir.file("percent.gltf"), 0, &error);
        QVERIFY2(percent, error.c_str());
        QCOMPARE(percent->material.texture(TextureSlot::Emissive).path, dir.file("100%zz.png"));
        QCOMPARE(percent->missingTextures.size(), size_t(1)); // reported, path kept
        MaterialDocument missing;
        missing.material.texture(TextureSlot::Height).path = dir.file("gone.png");
        QCOMPARE(exportMaterialGltf(missing, dir.file("x.gltf")),
                 dir.file("x.gltf") + ": textures.height: " + dir.file("gone.png") + ": file not found");
        QVERIFY(!fs::exists(dir.file("x.gltf")));
    }
};

QTEST_GUILESS_MAIN(MaterialGltfTest)
#include "test_material_gltf.moc"
