// glTF's alphaMode / baseColorFactor alpha / alphaCutoff and KHR_materials_volume through the material
// export, the import and the model loader (docs/opacity.md, docs/lobe-volume.md).
#include "gltf/gltf_loader.h"
#include "gltf/material_gltf.h"
#include "material/material_json.h"
#include "support/test_support.h"
#include "test_gltf_fixtures.h"

#include <QTest>

#include <cmath>

using namespace lookbench;
using nlohmann::json;

namespace {
json exportedMaterial(const MaterialDocument& doc, const std::string& path, json* file = nullptr)
{
    if (const std::string e = exportMaterialGltf(doc, path); !e.empty())
        return json{{"error", e}};
    const json parsed = json::parse(test::readFileBytes(path));
    if (file)
        *file = parsed;
    return parsed["materials"][0];
}
} // namespace

class GltfOpacityVolumeTest : public QObject {
    Q_OBJECT
private slots:
    // Blend: alphaMode BLEND and the opacity as baseColorFactor's alpha; mask adds the cutoff; both
    // come back through the import and the model loader.
    void alphaModesRoundTrip()
    {
        test::TempDir dir;
        for (AlphaMode mode : {AlphaMode::Blend, AlphaMode::Mask}) {
            MaterialDocument doc;
            doc.material.baseColor = glm::vec3(0.5f, 0.25f, 1.0f);
            doc.material.alphaMode = mode;
            doc.material.opacity = 0.375f;
            doc.material.alphaCutoff = 0.625f;
            const std::string path = dir.file(std::string(alphaModeName(mode)) + ".gltf");
            const json material = exportedMaterial(doc, path);
            QVERIFY2(!material.contains("error"), material.dump().c_str());
            QCOMPARE(material["alphaMode"].get<std::string>(), std::string(mode == AlphaMode::Blend ? "BLEND" : "MASK"));
            QVERIFY2(material["pbrMetallicRoughness"]["baseColorFactor"] == json({0.5, 0.25, 1.0, 0.375}),
                     material.dump().c_str());
            QCOMPARE(material.contains("alphaCutoff"), mode == AlphaMode::Mask); // the validator flags it elsewhere
            std::string error;
            const auto back = importGltfMaterial(path, 0, &error, dir.file("x"));
            QVERIFY2(back, error.c_str());
            QCOMPARE(back->material.alphaMode, mode);
            QCOMPARE(back->material.opacity, 0.375f);
            QCOMPARE(back->material.baseColor, glm::vec3(0.5f, 0.25f, 1.0f));
            QCOMPARE(back->material.alphaCutoff, mode == AlphaMode::Mask ? 0.625f : 0.5f);
            const auto model = loadGltf(path, {}, &error);
            QVERIFY2(model, error.c_str());
            QCOMPARE(model->materials.at(0).alphaMode, mode);
            QCOMPARE(model->materials.at(0).baseColorFactor.a, 0.375f);
            QCOMPARE(model->materials.at(0).material.opacity, 0.375f);
        }
        // Opaque says nothing of alpha (glTF ignores it there).
        MaterialDocument opaque;
        opaque.material.opacity = 0.25f;
        const json material = exportedMaterial(opaque, dir.file("opaque.gltf"));
        QVERIFY(!material.contains("alphaMode") && !material.contains("alphaCutoff"));
        const json base = material.value("pbrMetallicRoughness", json::object()).value("baseColorFactor", json::array({1, 1, 1, 1}));
        QCOMPARE(base[3].get<double>(), 1.0);
    }

    // An alpha out of range is clamped; an unknown mode is opaque (the loader warns).
    void badAlphaIsClampedOrOpaque()
    {
        test::TempDir dir;
        gltftest::Builder b = gltftest::quadModel();
        b.add("materials", json::parse(R"({"alphaMode": "SOMETIMES", "alphaCutoff": 3,
                                           "pbrMetallicRoughness": {"baseColorFactor": [1, 1, 1, -2]}})"));
        b.doc["meshes"][0]["primitives"][0]["material"] = 0;
        const std::string path = b.write(dir.path(), "bad");
        std::string error;
        const auto back = importGltfMaterial(path, 0, &error, dir.file("x"));
        QVERIFY2(back, error.c_str());
        QCOMPARE(back->material.alphaMode, AlphaMode::Opaque);
        QCOMPARE(back->material.opacity, 0.0f);
        QCOMPARE(back->material.alphaCutoff, 1.0f);
        const auto model = loadGltf(path, {}, &error);
        QVERIFY2(model, error.c_str());
        bool warned = false;
        for (const std::string& w : model->warnings)
            warned = warned || w.find("invalid alphaMode 'SOMETIMES'") != std::string::npos;
        QVERIFY(warned);
    }

    // KHR_materials_volume: factors and the thickness texture out and back; an infinite distance
    // (the default) is left out of the file.
    void volumeRoundTrips()
    {
        test::TempDir dir;
        gltftest::writePng(dir.file("thick.png"), 2, 2, std::vector<std::uint8_t>(16, 128));
        MaterialDocument doc;
        Material& m = doc.material;
        m.transmission = 1.0f;
        m.thickness = 0.75f;
        m.attenuationColor = glm::vec3(0.25f, 0.5f, 0.875f);
        m.attenuationDistance = 0.125f;
        m.texture(TextureSlot::Thickness).path = dir.file("thick.png");
        json file;
        const json material = exportedMaterial(doc, dir.file("glass.gltf"), &file);
        QVERIFY2(!material.contains("error"), material.dump().c_str());
        const json& volume = material["extensions"]["KHR_materials_volume"];
        QCOMPARE(volume["thicknessFactor"].get<double>(), 0.75);
        QVERIFY2(volume["attenuationColor"] == json({0.25, 0.5, 0.875}), volume.dump().c_str());
        QCOMPARE(volume["attenuationDistance"].get<double>(), 0.125);
        QVERIFY(volume["thicknessTexture"]["index"].is_number_integer());
        const json used = file["extensionsUsed"];
        QVERIFY(std::find(used.begin(), used.end(), "KHR_materials_volume") != used.end());
        std::string error;
        const auto back = importGltfMaterial(dir.file("glass.gltf"), 0, &error, dir.file("x"));
        QVERIFY2(back, error.c_str());
        QCOMPARE(back->material.thickness, 0.75f);
        QCOMPARE(back->material.attenuationColor, m.attenuationColor);
        QCOMPARE(back->material.attenuationDistance, 0.125f);
        QVERIFY(!back->material.texture(TextureSlot::Thickness).path.empty());

        m.attenuationDistance = std::numeric_limits<float>::infinity();
        m.texture(TextureSlot::Thickness).path.clear();
        const json infinite = exportedMaterial(doc, dir.file("clear.gltf"));
        QVERIFY(!infinite["extensions"]["KHR_materials_volume"].contains("attenuationDistance"));
        const auto clear = importGltfMaterial(dir.file("clear.gltf"), 0, &error, dir.file("y"));
        QVERIFY2(clear, error.c_str());
        QVERIFY(std::isinf(clear->material.attenuationDistance));
    }

    // A file that requires the extension loads (no longer refused), with the factors read.
    void requiredVolumeExtensionLoads()
    {
        test::TempDir dir;
        gltftest::Builder b = gltftest::quadModel();
        b.add("materials", json::parse(R"({"extensions": {
            "KHR_materials_transmission": {"transmissionFactor": 1},
            "KHR_materials_volume": {"thicknessFactor": 0.5, "attenuationColor": [0.5, 1, 1], "attenuationDistance": 2}}})"));
        b.doc["meshes"][0]["primitives"][0]["material"] = 0;
        b.doc["extensionsUsed"] = {"KHR_materials_transmission", "KHR_materials_volume"};
        b.doc["extensionsRequired"] = {"KHR_materials_volume"};
        std::string error;
        const auto model = loadGltf(b.write(dir.path(), "required"), {}, &error);
        QVERIFY2(model, error.c_str());
        QVERIFY(model->warnings.empty());
        const Material& m = model->materials.at(0).material;
        QCOMPARE(m.thickness, 0.5f);
        QCOMPARE(m.attenuationColor, glm::vec3(0.5f, 1.0f, 1.0f));
        QCOMPARE(m.attenuationDistance, 2.0f);
    }
};

QTEST_GUILESS_MAIN(GltfOpacityVolumeTest)
#include "test_gltf_opacity_volume.moc"
