// The material JSON document: round trip, unknown fields, every malformed field refused with its name,
// schema versions, atomic save under a simulated crash, missing textures keeping their paths.
#include "material/material_json.h"
#include "material/material_parameters.h"
#include "support/test_support.h"

#include <QTest>

#include <cmath>

#include <filesystem>
#include <sys/wait.h>
#include <unistd.h>

using namespace lookbench;
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::vector<std::string> folderEntries(const fs::path& folder)
{
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(folder))
        names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

// A document with every field off its default and one unknown field at each level.
json fullDocument()
{
    return json::parse(R"({
      "schemaVersion": 1, "name": "Test brick", "baseColor": [0.5, 0.25, 0.125], "metallic": 0.25,
      "roughness": 0.75, "aoStrength": 0.5, "normalStrength": 2.0, "parallaxScale": 0.04,
      "parallaxMinSteps": 4, "parallaxMaxSteps": 32, "parallaxShadows": true, "emissiveColor": [1, 0.5, 0],
      "emissiveStrength": 3.0, "ior": 1.33, "transmission": 0.5, "specularOcclusion": 0.75,
      "uvTiling": [2, 3], "uvOffset": [0.25, -0.5], "normalConvention": "directx",
      "textures": {
        "baseColor": {"path": "tex/albedo.png", "colorSpace": "srgb", "note": "from the scan"},
        "orm": {"path": "tex/orm.png"},
        "normal": {"path": "tex/normal.png", "colorSpace": "raw"},
        "height": {"path": "../shared/height.png", "colorSpace": "linear"},
        "emissive": {"path": "tex/glow.exr", "colorSpace": "ocio", "ocioColorSpace": "ACEScg"},
        "futureSlot": {"path": "tex/cc.png"}
      },
      "author": {"name": "someone", "tags": ["a", "b"]}
    })");
}

} // namespace

class MaterialJsonTest : public QObject {
    Q_OBJECT
private slots:
    void loadsEveryField()
    {
        test::TempDir dir;
        test::writeTextFile(dir.file("m.json"), fullDocument().dump());
        std::string error;
        const auto doc = loadMaterial(dir.file("m.json"), &error);
        QVERIFY2(doc, error.c_str());
        const Material& m = doc->material;
        QCOMPARE(m.name, std::string("Test brick"));
        QCOMPARE(m.baseColor, glm::vec3(0.5f, 0.25f, 0.125f));
        QCOMPARE(m.metallic, 0.25f);
        QCOMPARE(m.roughness, 0.75f);
        QCOMPARE(m.parallaxMinSteps, 4);
        QCOMPARE(m.parallaxMaxSteps, 32);
        QVERIFY(m.parallaxShadows);
        QCOMPARE(m.emissiveStrength, 3.0f);
        QCOMPARE(m.uvTiling, glm::vec2(2.0f, 3.0f));
        QCOMPARE(m.normalConvention, NormalConvention::DirectX);
        // In memory, texture paths are absolute against the file's folder.
        QCOMPARE(m.texture(TextureSlot::BaseColor).path, (fs::path(dir.path()) / "tex/albedo.png").string());
        QCOMPARE(m.texture(TextureSlot::Height).path,
                 (fs::path(dir.path()).parent_path() / "shared/height.png").string());
        QCOMPARE(m.texture(TextureSlot::Normal).colorSpace, TextureColorSpace::Raw);
        QCOMPARE(m.texture(TextureSlot::Orm).colorSpace, TextureColorSpace::Raw); // the slot's default
        QCOMPARE(m.texture(TextureSlot::Emissive).colorSpace, TextureColorSpace::Ocio);
        QCOMPARE(m.texture(TextureSlot::Emissive).ocioColorSpace, std::string("ACEScg"));
        // Only what this build does not know is left in unknownFields.
        // (QCOMPARE cannot take nlohmann::json: Qt's overloads try to convert it to qfloat16.)
        QVERIFY2(doc->unknownFields == json::parse(R"({"author": {"name": "someone", "tags": ["a", "b"]},
            "textures": {"baseColor": {"note": "from the scan"}, "futureSlot": {"path": "tex/cc.png"}}})"),
                 doc->unknownFields.dump().c_str());
    }

    void missingOptionalFieldsTakeDefaults()
    {
        std::string error;
        const auto doc = parseMaterial(R"({"schemaVersion": 1})", "/tmp/x/m.json", &error);
        QVERIFY2(doc, error.c_str());
        QVERIFY(doc->material == Material{});
        QVERIFY(doc->unknownFields.empty());
    }

    void roundTripKeepsEverything()
    {
        test::TempDir dir;
        test::writeTextFile(dir.file("a.json"), fullDocument().dump());
        std::string error;
        const auto first = loadMaterial(dir.file("a.json"), &error);
        QVERIFY2(first, error.c_str());
        QCOMPARE(saveMaterial(*first, dir.file("b.json")), std::string());
        const auto second = loadMaterial(dir.file("b.json"), &error);
        QVERIFY2(second, error.c_str());
        QVERIFY(first->sameContent(*second));
        // Saving the reloaded document again is byte-identical: the output is a fixed point.
        QCOMPARE(saveMaterial(*second, dir.file("c.json")), std::string());
        QCOMPARE(test::readFileBytes(dir.file("c.json")), test::readFileBytes(dir.file("b.json")));
        // Unknown fields are in the file itself, not only in memory.
        const json saved = json::parse(test::readFileBytes(dir.file("b.json")));
        QVERIFY2(saved["author"]["tags"][1] == json("b"), saved.dump().c_str());
        QVERIFY2(saved["textures"]["baseColor"]["note"] == json("from the scan"), saved.dump().c_str());
        QVERIFY2(saved["textures"]["futureSlot"]["path"] == json("tex/cc.png"), saved.dump().c_str());
        QVERIFY2(saved["textures"]["height"]["path"] == json("../shared/height.png"), saved.dump().c_str());
        // Floats are written in their shortest form, not as the nearest double's digits.
        const std::string text = test::readFileBytes(dir.file("b.json"));
        QVERIFY2(text.find("\"parallaxScale\": 0.04,") != std::string::npos, text.c_str());
        QVERIFY2(text.find("\"ior\": 1.33,") != std::string::npos, text.c_str());
    }

    void pathsSharingOnlyTheRootStayAbsolute()
    {
        test::TempDir dir;
        MaterialDocument doc;
        doc.material.texture(TextureSlot::Height).path = "/usr/share/lookbench-test/height.png";
        QCOMPARE(saveMaterial(doc, dir.file("m.json")), std::string());
        const json saved = json::parse(test::readFileBytes(dir.file("m.json")));
        QVERIFY2(saved["textures"]["height"]["path"] == json("/usr/share/lookbench-test/height.png"), saved.dump().c_str());
    }

    void saveRewritesPathsRelativeToTheNewFolder()
    {
        test::TempDir dir;
        fs::create_directories(dir.file("deep/er"));
        test::writeTextFile(dir.file("a.json"), fullDocument().dump());
        std::string error;
        const auto doc = loadMaterial(dir.file("a.json"), &error);
        QVERIFY2(doc, error.c_str());
        QCOMPARE(saveMaterial(*doc, dir.file("deep/er/moved.json")), std::string());
        const json saved = json::parse(test::readFileBytes(dir.file("deep/er/moved.json")));
        QVERIFY2(saved["textures"]["baseColor"]["path"] == json("../../tex/albedo.png"), saved.dump().c_str());
        const auto moved = loadMaterial(dir.file("deep/er/moved.json"), &error);
        QVERIFY2(moved, error.c_str());
        QVERIFY(moved->sameContent(*doc)); // the same absolute files
    }

    void malformedFieldsAreRefusedByName_data()
    {
        QTest::addColumn<QString>("patch");  // merged into a valid document
        QTest::addColumn<QString>("field");  // must appear in the error as ": <field>: "
        const char* numberFields[] = {"metallic", "roughness", "aoStrength", "normalStrength", "parallaxScale",
                                      "emissiveStrength", "ior", "transmission", "specularOcclusion"};
        for (const char* f : numberFields) {
            QTest::addRow("%s string", f) << QString(R"({"%1": "0.5"})").arg(f) << QString(f);
            QTest::addRow("%s null", f) << QString(R"({"%1": null})").arg(f) << QString(f);
            QTest::addRow("%s out of range", f) << QString(R"({"%1": -1})").arg(f) << QString(f);
        }
        QTest::addRow("metallic above 1") << R"({"metallic": 1.01})" << "metallic";
        QTest::addRow("roughness above 1") << R"({"roughness": 2})" << "roughness";
        QTest::addRow("ior below 1") << R"({"ior": 0.5})" << "ior";
        QTest::addRow("name number") << R"({"name": 5})" << "name";
        QTest::addRow("baseColor short") << R"({"baseColor": [1, 1]})" << "baseColor";
        QTest::addRow("baseColor string") << R"({"baseColor": "red"})" << "baseColor";
        QTest::addRow("baseColor element") << R"({"baseColor": [1, "x", 1]})" << "baseColor[1]";
        QTest::addRow("baseColor above 1") << R"({"baseColor": [1, 1, 1.5]})" << "baseColor[2]";
        QTest::addRow("emissiveColor negative") << R"({"emissiveColor": [0, -1, 0]})" << "emissiveColor[1]";
        QTest::addRow("uvTiling zero") << R"({"uvTiling": [0, 1]})" << "uvTiling[0]";
        QTest::addRow("uvTiling object") << R"({"uvTiling": {"x": 1}})" << "uvTiling";
        QTest::addRow("uvOffset three") << R"({"uvOffset": [0, 0, 0]})" << "uvOffset";
        QTest::addRow("minSteps float") << R"({"parallaxMinSteps": 8.5})" << "parallaxMinSteps";
        QTest::addRow("minSteps zero") << R"({"parallaxMinSteps": 0})" << "parallaxMinSteps";
        QTest::addRow("maxSteps string") << R"({"parallaxMaxSteps": "48"})" << "parallaxMaxSteps";
        QTest::addRow("maxSteps below min") << R"({"parallaxMinSteps": 16, "parallaxMaxSteps": 8})"
                                            << "parallaxMaxSteps";
        QTest::addRow("shadows number") << R"({"parallaxShadows": 1})" << "parallaxShadows";
        QTest::addRow("convention bool") << R"({"normalConvention": true})" << "normalConvention";
        QTest::addRow("convention unknown") << R"({"normalConvention": "vulkan"})" << "normalConvention";
        QTest::addRow("textures array") << R"({"textures": []})" << "textures";
        QTest::addRow("slot string") << R"({"textures": {"normal": "n.png"}})" << "textures.normal";
        QTest::addRow("slot path number") << R"({"textures": {"orm": {"path": 3}}})" << "textures.orm.path";
        QTest::addRow("colour space unknown") << R"({"textures": {"baseColor": {"path": "a.png", "colorSpace": "p3"}}})"
                                              << "textures.baseColor.colorSpace";
        QTest::addRow("colour space number") << R"({"textures": {"height": {"path": "a.png", "colorSpace": 1}}})"
                                             << "textures.height.colorSpace";
        QTest::addRow("ocio without name") << R"({"textures": {"emissive": {"path": "a.exr", "colorSpace": "ocio"}}})"
                                           << "textures.emissive.ocioColorSpace";
        QTest::addRow("ocio name number") << R"({"textures": {"emissive": {"path": "a.exr", "ocioColorSpace": 2}}})"
                                          << "textures.emissive.ocioColorSpace";
        QTest::addRow("version string") << R"({"schemaVersion": "1"})" << "schemaVersion";
        QTest::addRow("version zero") << R"({"schemaVersion": 0})" << "schemaVersion";
        QTest::addRow("version float") << R"({"schemaVersion": 1.5})" << "schemaVersion";
    }
    void malformedFieldsAreRefusedByName()
    {
        QFETCH(QString, patch);
        QFETCH(QString, field);
        json doc = json::parse(R"({"schemaVersion": 1, "name": "ok"})");
        doc.update(json::parse(patch.toStdString())); // not merge_patch: that drops null values
        std::string error;
        QVERIFY(!parseMaterial(doc.dump(), "/some/where/bad.json", &error));
        const std::string expected = "/some/where/bad.json: " + field.toStdString() + ": ";
        QVERIFY2(error.rfind(expected, 0) == 0, error.c_str());
        QVERIFY2(error.size() > expected.size() + 5, error.c_str()); // a reason follows the field
    }

    void newerSchemaVersionIsRefusedClearly()
    {
        std::string error;
        QVERIFY(!parseMaterial(R"({"schemaVersion": 3, "name": "future"})", "f.json", &error));
        QVERIFY2(error.find("f.json: schemaVersion: version 3 is newer") == 0, error.c_str());
        QVERIFY2(error.find("(up to 2)") != std::string::npos, error.c_str());
        QVERIFY2(error.find("update Lookbench") != std::string::npos, error.c_str());
    }

    // Schema 2 (the layered lobes): a version 1 file opens unchanged, every lobe off at glTF's
    // defaults, and is saved as version 2; a version 2 file's lobe keys and coat normal slot are read.
    void versionOneOpensAndSavesAsTwo()
    {
        std::string error;
        const auto v1 = parseMaterial(R"({"schemaVersion": 1, "name": "old", "metallic": 0.5})", "/tmp/x/o.json", &error);
        QVERIFY2(v1, error.c_str());
        Material expected;
        expected.name = "old";
        expected.metallic = 0.5f;
        QVERIFY(v1->material == expected);
        QCOMPARE(v1->material.clearcoat, 0.0f);
        QCOMPARE(v1->material.sheenColor, glm::vec3(0.0f));
        QCOMPARE(v1->material.specular, 1.0f);
        QCOMPARE(v1->material.specularColor, glm::vec3(1.0f));
        const json saved = json::parse(materialToJson(*v1, "/tmp/x"));
        QCOMPARE(saved["schemaVersion"].get<int>(), 2);
        QCOMPARE(saved["clearcoat"].get<double>(), 0.0);

        const auto v2 = parseMaterial(R"({"schemaVersion": 2, "clearcoat": 0.75, "clearcoatRoughness": 0.125,
            "sheenColor": [0.5, 0.25, 1], "sheenRoughness": 0.5, "specular": 0.25, "specularColor": [1, 0.5, 0],
            "textures": {"clearcoatNormal": {"path": "coat.png"}}})",
                                      "/tmp/x/n.json", &error);
        QVERIFY2(v2, error.c_str());
        QCOMPARE(v2->material.clearcoat, 0.75f);
        QCOMPARE(v2->material.clearcoatRoughness, 0.125f);
        QCOMPARE(v2->material.sheenColor, glm::vec3(0.5f, 0.25f, 1.0f));
        QCOMPARE(v2->material.sheenRoughness, 0.5f);
        QCOMPARE(v2->material.specular, 0.25f);
        QCOMPARE(v2->material.specularColor, glm::vec3(1.0f, 0.5f, 0.0f));
        QCOMPARE(v2->material.texture(TextureSlot::ClearcoatNormal).path, std::string("/tmp/x/coat.png"));
        QVERIFY(v2->unknownFields.empty());
        // Out of range is refused with the field named, as for every parameter.
        QVERIFY(!parseMaterial(R"({"schemaVersion": 2, "clearcoat": 1.5})", "c.json", &error));
        QVERIFY2(error.find("c.json: clearcoat") == 0, error.c_str());
        QVERIFY(!parseMaterial(R"({"schemaVersion": 2, "sheenColor": [0, -1, 0]})", "s.json", &error));
        QVERIFY2(error.find("s.json: sheenColor[1]") == 0, error.c_str());
    }

    // Opacity and volume (schema 2): alphaMode by name, the thickness slot, an infinite attenuation
    // distance written by leaving the key out and read back from its absence.
    void opacityAndVolumeRoundTrip()
    {
        std::string error;
        const auto doc = parseMaterial(R"({"schemaVersion": 2, "alphaMode": "mask", "opacity": 0.25,
            "alphaCutoff": 0.75, "thickness": 0.5, "attenuationColor": [0.5, 1, 0.25], "attenuationDistance": 2,
            "textures": {"thickness": {"path": "t.png"}}})",
                                       "/tmp/x/g.json", &error);
        QVERIFY2(doc, error.c_str());
        const Material& m = doc->material;
        QCOMPARE(m.alphaMode, AlphaMode::Mask);
        QCOMPARE(m.opacity, 0.25f);
        QCOMPARE(m.alphaCutoff, 0.75f);
        QCOMPARE(m.thickness, 0.5f);
        QCOMPARE(m.attenuationColor, glm::vec3(0.5f, 1.0f, 0.25f));
        QCOMPARE(m.attenuationDistance, 2.0f);
        QCOMPARE(m.texture(TextureSlot::Thickness).path, std::string("/tmp/x/t.png"));
        const auto again = parseMaterial(materialToJson(*doc, "/tmp/x"), "/tmp/x/g.json", &error);
        QVERIFY2(again, error.c_str());
        QVERIFY(again->material == m);

        const json defaults = json::parse(materialToJson(MaterialDocument{}, "/tmp/x"));
        QCOMPARE(defaults["alphaMode"].get<std::string>(), std::string("opaque"));
        QVERIFY(!defaults.contains("attenuationDistance"));
        const auto back = parseMaterial(defaults.dump(), "/tmp/x/d.json", &error);
        QVERIFY2(back, error.c_str());
        QVERIFY(std::isinf(back->material.attenuationDistance));
        QVERIFY(back->material == Material{});

        QVERIFY(!parseMaterial(R"({"schemaVersion": 2, "alphaMode": "BLEND"})", "a.json", &error));
        QVERIFY2(error.find("a.json: alphaMode: unknown value \"BLEND\" (expected opaque, mask or blend)") == 0,
                 error.c_str());
        QVERIFY(!parseMaterial(R"({"schemaVersion": 2, "attenuationDistance": 0})", "d.json", &error));
        QVERIFY2(error.find("d.json: attenuationDistance") == 0, error.c_str());
        QVERIFY(!parseMaterial(R"({"schemaVersion": 2, "opacity": 1.5})", "o.json", &error));
        QVERIFY2(error.find("o.json: opacity") == 0, error.c_str());
    }

    // KHR_materials_anisotropy's keys (docs/lobe-anisotropy.md): strength, rotation in radians and the
    // direction map's slot; absent they are glTF's defaults (isotropic), and they round-trip.
    void anisotropyKeysRoundTrip()
    {
        std::string error;
        const auto v1 = parseMaterial(R"({"schemaVersion": 1})", "/tmp/x/o.json", &error);
        QVERIFY2(v1, error.c_str());
        QCOMPARE(v1->material.anisotropy, 0.0f);
        QCOMPARE(v1->material.anisotropyRotation, 0.0f);
        const auto m = parseMaterial(R"({"schemaVersion": 2, "anisotropy": 0.625, "anisotropyRotation": -1.5,
            "textures": {"anisotropy": {"path": "brush.png"}}})",
                                     "/tmp/x/a.json", &error);
        QVERIFY2(m, error.c_str());
        QCOMPARE(m->material.anisotropy, 0.625f);
        QCOMPARE(m->material.anisotropyRotation, -1.5f);
        QCOMPARE(m->material.texture(TextureSlot::Anisotropy).path, std::string("/tmp/x/brush.png"));
        QCOMPARE(m->material.texture(TextureSlot::Anisotropy).colorSpace, TextureColorSpace::Raw);
        const json saved = json::parse(materialToJson(*m, "/tmp/x"));
        QCOMPARE(saved["anisotropy"].get<double>(), 0.625);
        QCOMPARE(saved["anisotropyRotation"].get<double>(), -1.5);
        QCOMPARE(saved["textures"]["anisotropy"]["path"].get<std::string>(), std::string("brush.png"));
        QVERIFY(!parseMaterial(R"({"schemaVersion": 2, "anisotropy": 2})", "b.json", &error));
        QVERIFY2(error.find("b.json: anisotropy") == 0, error.c_str());
    }

    // KHR_materials_iridescence's keys (docs/lobe-iridescence.md): factor, film IOR, the thickness
    // range [min, max] in nm and the two maps' slots; absent they are glTF's defaults (no film).
    void iridescenceKeysRoundTrip()
    {
        std::string error;
        const auto v1 = parseMaterial(R"({"schemaVersion": 1})", "/tmp/x/o.json", &error);
        QVERIFY2(v1, error.c_str());
        QCOMPARE(v1->material.iridescence, 0.0f);
        QCOMPARE(v1->material.iridescenceIor, 1.3f);
        QCOMPARE(v1->material.iridescenceThickness, glm::vec2(100.0f, 400.0f));
        const auto m = parseMaterial(R"({"schemaVersion": 2, "iridescence": 0.75, "iridescenceIor": 1.8,
            "iridescenceThickness": [250, 640],
            "textures": {"iridescence": {"path": "film.png"}, "iridescenceThickness": {"path": "thick.png"}}})",
                                     "/tmp/x/i.json", &error);
        QVERIFY2(m, error.c_str());
        QCOMPARE(m->material.iridescence, 0.75f);
        QCOMPARE(m->material.iridescenceIor, 1.8f);
        QCOMPARE(m->material.iridescenceThickness, glm::vec2(250.0f, 640.0f));
        QCOMPARE(m->material.texture(TextureSlot::Iridescence).path, std::string("/tmp/x/film.png"));
        QCOMPARE(m->material.texture(TextureSlot::IridescenceThickness).path, std::string("/tmp/x/thick.png"));
        const json saved = json::parse(materialToJson(*m, "/tmp/x"));
        QCOMPARE(saved["iridescence"].get<double>(), 0.75);
        QCOMPARE(saved["iridescenceIor"].get<double>(), 1.8);
        QVERIFY2(saved["iridescenceThickness"] == json::array({250.0, 640.0}), saved.dump().c_str());
        QCOMPARE(saved["textures"]["iridescence"]["path"].get<std::string>(), std::string("film.png"));
        QCOMPARE(saved["textures"]["iridescenceThickness"]["path"].get<std::string>(), std::string("thick.png"));
        QVERIFY(!parseMaterial(R"({"schemaVersion": 2, "iridescenceThickness": [100, -4]})", "t.json", &error));
        QVERIFY2(error.find("t.json: iridescenceThickness") == 0, error.c_str());
        QVERIFY(!parseMaterial(R"({"schemaVersion": 2, "iridescenceThickness": 300})", "u.json", &error));
        QVERIFY2(error.find("u.json: iridescenceThickness") == 0, error.c_str());
        QVERIFY(!parseMaterial(R"({"schemaVersion": 2, "iridescenceIor": 0.5})", "v.json", &error));
        QVERIFY2(error.find("v.json: iridescenceIor") == 0, error.c_str());
    }

    void missingSchemaVersionIsRefused()
    {
        std::string error;
        QVERIFY(!parseMaterial(R"({"name": "no version"})", "n.json", &error));
        QVERIFY2(error.find("n.json: schemaVersion: missing") == 0, error.c_str());
    }

    void brokenJsonNamesLineAndColumn()
    {
        std::string error;
        // The stray 'x' is on line 3, column 15.
        QVERIFY(!parseMaterial("{\n  \"schemaVersion\": 1,\n  \"metallic\": x\n}", "broken.json", &error));
        QVERIFY2(error.find("broken.json: line 3, column 15: syntax error") == 0, error.c_str());
        QVERIFY(!parseMaterial("{\"schemaVersion\": 1,", "cut.json", &error));
        QVERIFY2(error.find("cut.json: line 1, column") == 0, error.c_str());
        QVERIFY(!parseMaterial("[1, 2]", "array.json", &error));
        QVERIFY2(error.find("array.json: (document): expected a JSON object") == 0, error.c_str());
    }

    void missingFileIsReported()
    {
        std::string error;
        QVERIFY(!loadMaterial("/nonexistent/folder/m.json", &error));
        QCOMPARE(error, std::string("/nonexistent/folder/m.json: file not found"));
        test::TempDir dir;
        QVERIFY(!loadMaterial(dir.path(), &error));
        QCOMPARE(error, dir.path() + ": is a folder, not a file");
    }

    void missingTexturesKeepTheirPaths()
    {
        test::TempDir dir;
        fs::create_directories(dir.file("tex"));
        test::writeTextFile(dir.file("tex/albedo.png"), "not checked here");
        test::writeTextFile(dir.file("m.json"), R"({"schemaVersion": 1, "textures": {
            "baseColor": {"path": "tex/albedo.png"}, "normal": {"path": "tex/gone.png"}}})");
        std::string error;
        const auto doc = loadMaterial(dir.file("m.json"), &error);
        QVERIFY2(doc, error.c_str());
        QCOMPARE(doc->missingTextures.size(), size_t(1));
        QCOMPARE(doc->missingTextures[0].slot, TextureSlot::Normal);
        QCOMPARE(doc->missingTextures[0].path, dir.file("tex/gone.png"));
        QCOMPARE(doc->material.texture(TextureSlot::Normal).path, dir.file("tex/gone.png"));
        QCOMPARE(saveMaterial(*doc, dir.file("again.json")), std::string());
        const json saved = json::parse(test::readFileBytes(dir.file("again.json")));
        QVERIFY2(saved["textures"]["normal"]["path"] == json("tex/gone.png"), saved.dump().c_str());
    }

    void failedSaveLeavesOldFileAndNoTemporary()
    {
        test::TempDir dir;
        const std::string target = dir.file("m.json");
        test::writeTextFile(target, fullDocument().dump(2));
        const std::string before = test::readFileBytes(target);
        std::string error;
        auto doc = loadMaterial(target, &error);
        QVERIFY2(doc, error.c_str());
        doc->material.name = "Changed";
        // A crash between write and rename: the temporary is complete, then the save is abandoned.
        bool sawTemporary = false;
        error = saveMaterial(*doc, target, [&](const fs::path& temp) -> std::string {
            sawTemporary = json::parse(test::readFileBytes(temp.string()))["name"] == "Changed" && temp.parent_path() == dir.path();
            return "simulated crash";
        });
        QVERIFY(sawTemporary);
        QCOMPARE(error, target + ": simulated crash");
        QCOMPARE(test::readFileBytes(target), before);
        QCOMPARE(folderEntries(dir.path()), std::vector<std::string>{"m.json"});
        // The same when the writer throws.
        error = saveMaterial(*doc, target, [](const fs::path&) -> std::string { throw std::runtime_error("disk gone"); });
        QCOMPARE(error, target + ": interrupted: disk gone");
        QCOMPARE(test::readFileBytes(target), before);
        QCOMPARE(folderEntries(dir.path()), std::vector<std::string>{"m.json"});
    }

    void killedProcessLeavesOldFileIntact()
    {
        test::TempDir dir;
        const std::string target = dir.file("m.json");
        test::writeTextFile(target, fullDocument().dump(2));
        const std::string before = test::readFileBytes(target);
        std::string error;
        auto doc = loadMaterial(target, &error);
        QVERIFY2(doc, error.c_str());
        doc->material.name = "Never saved";
        // A real crash: the child dies inside the save, with no chance to clean up.
        const pid_t child = fork();
        if (child == 0) {
            saveMaterial(*doc, target, [](const fs::path&) -> std::string { _exit(3); });
            _exit(0);
        }
        int status = 0;
        QCOMPARE(waitpid(child, &status, 0), child);
        QVERIFY(WIFEXITED(status) && WEXITSTATUS(status) == 3);
        QCOMPARE(test::readFileBytes(target), before);
        const auto reloaded = loadMaterial(target, &error);
        QVERIFY2(reloaded, error.c_str());
        QCOMPARE(reloaded->material.name, std::string("Test brick"));
    }

    void schemaAgreesWithTheReader()
    {
        const json schema = json::parse(test::readFileBytes(test::resourcePath("schema/material.schema.json")));
        // The schema's defaults are the reader's defaults.
        json defaults = {{"schemaVersion", 1}};
        for (const auto& [key, property] : schema["properties"].items())
            if (property.contains("default"))
                defaults[key] = property["default"];
        QVERIFY(defaults.size() > 15);
        std::string error;
        const auto doc = parseMaterial(defaults.dump(), "/x/defaults.json", &error);
        QVERIFY2(doc, error.c_str());
        QVERIFY(doc->material == Material{});
        QVERIFY2(doc->unknownFields.empty(), doc->unknownFields.dump().c_str()); // every key was read
        // Everything the writer emits is described by the schema.
        const json written = json::parse(materialToJson(MaterialDocument{}, "/x"));
        for (const auto& [key, value] : written.items())
            QVERIFY2(schema["properties"].contains(key), key.c_str());
        for (size_t i = 0; i < kTextureSlotCount; ++i)
            QVERIFY(schema["properties"]["textures"]["properties"].contains(textureSlotName(TextureSlot(i))));
    }

    void schemaDescribesEveryParameterOfTheTable()
    {
        const json schema = json::parse(test::readFileBytes(test::resourcePath("schema/material.schema.json")));
        const json defaults = json::parse(materialToJson(MaterialDocument{}, "/x"));
        for (const MaterialParameter& p : materialParameters()) {
            QVERIFY2(schema["properties"].contains(p.key), p.key);
            const json& property = schema["properties"][p.key];
            const bool array = p.kind == ParameterKind::Colour || p.kind == ParameterKind::Vec2;
            const json& range = array ? property["items"] : property;
            QVERIFY2(range.contains("minimum") || p.kind == ParameterKind::Boolean, p.key);
            if (p.kind != ParameterKind::Boolean) {
                QCOMPARE(range["minimum"].get<double>(), p.min);
                // JSON has no infinity: an unbounded parameter (attenuationDistance) has no maximum.
                if (std::isinf(p.max))
                    QVERIFY2(!range.contains("maximum"), p.key);
                else
                    QCOMPARE(range["maximum"].get<double>(), p.max);
            }
            if (std::isfinite(parameterDefault(p)))
                QVERIFY2(property["default"] == defaults[p.key], p.key); // the table's default is the struct's
            else // an infinite default is written by leaving the key out
                QVERIFY2(!property.contains("default") && !defaults.contains(p.key), p.key);
            QVERIFY(p.uiMin >= p.min && p.uiMax <= p.max && p.uiMin < p.uiMax);
            QCOMPARE(findMaterialParameter(p.key), &p);
        }
    }

    void slotNamesRoundTrip()
    {
        for (size_t i = 0; i < kTextureSlotCount; ++i)
            QCOMPARE(textureSlotFromName(textureSlotName(TextureSlot(i))), std::optional(TextureSlot(i)));
        QVERIFY(!textureSlotFromName("albedo"));
    }
};

QTEST_GUILESS_MAIN(MaterialJsonTest)
#include "test_material_json.moc"
