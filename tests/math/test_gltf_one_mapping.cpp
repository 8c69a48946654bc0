// The model loader and the material import read a glTF material through one mapping
// (gltf/gltf_material_factors.h): one file loaded both ways gives the same factors, out-of-range
// values clamped alike to the material's valid ranges, and the loader says what it clamped.
#include "gltf/gltf_loader.h"
#include "gltf/material_gltf.h"
#include "support/test_support.h"
#include "test_gltf_fixtures.h"

#include <QTest>

using namespace lookbench;

class GltfOneMappingTest : public QObject {
    Q_OBJECT
private slots:
    void bothReadersGiveTheSameFactors_data()
    {
        QTest::addColumn<QByteArray>("material");
        QTest::addRow("in range") << QByteArray(R"({"name": "A",
            "pbrMetallicRoughness": {"baseColorFactor": [0.25, 0.5, 0.75, 0.5], "metallicFactor": 0.3, "roughnessFactor": 0.6},
            "normalTexture": {"index": 0, "scale": 0.7}, "emissiveFactor": [0.1, 0.2, 0.3],
            "extensions": {"KHR_materials_emissive_strength": {"emissiveStrength": 4},
                           "KHR_materials_ior": {"ior": 1.33}, "KHR_materials_transmission": {"transmissionFactor": 0.4}}})");
        QTest::addRow("out of range") << QByteArray(R"({"name": "B",
            "pbrMetallicRoughness": {"baseColorFactor": [2, -1, 0.5, 1], "metallicFactor": 1.5, "roughnessFactor": -0.1},
            "normalTexture": {"index": 0, "scale": 20}, "emissiveFactor": [0.5, 2, 0],
            "extensions": {"KHR_materials_emissive_strength": {"emissiveStrength": 5000},
                           "KHR_materials_ior": {"ior": 0}, "KHR_materials_transmission": {"transmissionFactor": 3}}})");
        QTest::addRow("negative normal scale, low ior") << QByteArray(R"({"name": "C",
            "normalTexture": {"index": 0, "scale": -2},
            "extensions": {"KHR_materials_ior": {"ior": 0.5}}})");
    }
    void bothReadersGiveTheSameFactors()
    {
        QFETCH(QByteArray, material);
        test::TempDir dir;
        gltftest::Builder b = gltftest::quadModel();
        gltftest::writePng(dir.file("n.png"), 2, 2, std::vector<std::uint8_t>(16, 128));
        b.add("images", {{"uri", "n.png"}});
        b.add("textures", {{"source", 0}});
        b.add("materials", gltftest::json::parse(material.toStdString()));
        b.doc["meshes"][0]["primitives"][0]["material"] = 0;
        b.doc["extensionsUsed"] = {"KHR_materials_emissive_strength", "KHR_materials_ior", "KHR_materials_transmission"};
        const std::string path = b.write(dir.path(), "m");

        std::string error;
        const auto model = loadGltf(path, {}, &error);
        QVERIFY2(model, error.c_str());
        const auto imported = importGltfMaterial(path, 0, &error, dir.file("extracted"));
        QVERIFY2(imported, error.c_str());
        const Material& a = model->materials.at(0).material;
        const Material& c = imported->material;
        QCOMPARE(a.baseColor, c.baseColor);
        QCOMPARE(a.metallic, c.metallic);
        QCOMPARE(a.roughness, c.roughness);
        QCOMPARE(a.normalStrength, c.normalStrength);
        QCOMPARE(a.emissiveColor, c.emissiveColor);
        QCOMPARE(a.emissiveStrength, c.emissiveStrength);
        QCOMPARE(a.ior, c.ior);
        QCOMPARE(a.transmission, c.transmission);
        // What the import gives is a valid material: it saves and loads back unchanged.
        QCOMPARE(saveMaterial(*imported, dir.file("m.json")), std::string());
        const auto reloaded = loadMaterial(dir.file("m.json"), &error);
        QVERIFY2(reloaded, error.c_str());
        QCOMPARE(reloaded->material.ior, c.ior);
        // The loader no longer calls the transmission extension unsupported.
        for (const std::string& w : model->warnings)
            QVERIFY2(w.find("unsupported") == std::string::npos, w.c_str());
    }
    void clampsAreNamed()
    {
        test::TempDir dir;
        gltftest::Builder b = gltftest::quadModel();
        b.add("materials", {{"name", "Hot"},
                            {"pbrMetallicRoughness", {{"metallicFactor", 1.5}}},
                            {"extensions", {{"KHR_materials_emissive_strength", {{"emissiveStrength", 5000}}}}}});
        b.doc["meshes"][0]["primitives"][0]["material"] = 0;
        std::string error;
        const auto model = loadGltf(b.write(dir.path(), "hot"), {}, &error);
        QVERIFY2(model, error.c_str());
        QCOMPARE(model->warnings, (std::vector<std::string>{
                                      "material 0 ('Hot'): metallicFactor 1.5 is outside [0, 1]; 1 used",
                                      "material 0 ('Hot'): emissiveStrength 5000 is outside [0, 1000]; 1000 used"}));
        QCOMPARE(model->materials.at(0).material.metallic, 1.0f);
        QCOMPARE(model->materials.at(0).material.emissiveStrength, 1000.0f);
    }
};

QTEST_GUILESS_MAIN(GltfOneMappingTest)
#include "test_gltf_one_mapping.moc"
