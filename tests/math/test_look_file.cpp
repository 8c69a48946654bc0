// The look document (scene/look_file.h): a round trip of every field, defaults for missing keys,
// unknown keys kept, paths relative to the look's folder, every malformed field refused by its key
// path, and a bounded fuzz (every truncation, seeded byte flips) that never crashes.
#include "scene/look_file.h"
#include "support/test_support.h"

#include <QTest>

#include <filesystem>
#include <limits>
#include <map>
#include <random>

using namespace lookbench;
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string readAll(const fs::path& p) { return test::readFileBytes(p.string()); }

DisplaySettings paneSettings(float ev, Tonemapper t, DisplayView view)
{
    DisplaySettings d;
    d.exposureEV = ev;
    d.tonemapper = t;
    d.whitePoint = 7.5f;
    d.encoding = DisplayEncoding::Gamma;
    d.gamma = 1.8f;
    d.ocioDisplay = "sRGB - Display";
    d.ocioView = "ACES 1.0 - SDR Video";
    d.ocioLook = "Filmic - High Contrast";
    d.ocioGamma = 1.25f;
    d.view = view;
    d.encode = false;
    return d;
}

Transform transform(float base)
{
    return {glm::vec3(base, base + 0.5f, -base), glm::vec3(10.0f, -20.0f, base * 10.0f), glm::vec3(0.5f, 2.0f, 1.5f)};
}

// A look with every field off its default, paths under `folder`.
LookDocument fullLook(const fs::path& folder)
{
    LookDocument doc;
    SceneDescription& s = doc.scene;
    s.material.roughness = 0.125f; // not part of the look: must not come back
    doc.materialPath = (folder / "materials/gold.json").string();
    doc.ocioConfigPath = (folder / "ocio/config.ocio").string();
    s.environment = {(folder / "hdri/sky.exr").string(), -45.0f, 1.5f, 2.5f, BackgroundMode::SolidColor, 0.25f,
                     glm::vec3(0.1f, 0.2f, 0.3f), true, false}; // issue 22: splitSun on, sunShadows off
    s.light = {false, glm::vec3(-1.0f, 4.0f, 0.5f), glm::vec3(1.0f, 0.9f, 0.8f), 42.0f, true, 0.25f};
    s.extraLights = {PointLight{true, glm::vec3(3.0f, 1.0f, -2.0f), glm::vec3(0.2f, 0.4f, 1.0f), 5.0f, true, 0.5f},
                     PointLight{false, glm::vec3(0.0f, -3.0f, 0.0f), glm::vec3(2.0f, 1.0f, 0.0f), 0.5f, true, 1.0f}};
    s.objects.showSphere = false;
    s.objects.showPlane = true;
    s.objects.showModel = false;
    s.objects.sphereTransform = transform(1.0f);
    s.objects.planeTransform = transform(-2.0f);
    s.objects.modelTransform = transform(3.0f);
    s.objects.modelPath = (folder / "models/teapot.glb").string();
    s.objects.applyMaterialToModel = true;
    s.objects.shadowCatcher = true; // issue 22
    s.camera = {glm::vec3(0.5f, -0.25f, 1.0f), 7.5f, 135.0f, -30.0f, 65.0f, 0.01f, 500.0f};
    s.display = paneSettings(1.5f, Tonemapper::AgX, DisplayView::FalseColour);
    s.display.encoding = DisplayEncoding::Ocio;
    s.compare.mode = CompareView::Mode::Quad;
    s.compare.divider = 0.3f;
    s.compare.otherPanes = {paneSettings(-1.0f, Tonemapper::Linear, DisplayView::Clipping),
                            paneSettings(2.0f, Tonemapper::Hable, DisplayView::FalseColour),
                            paneSettings(0.5f, Tonemapper::AcesHill, DisplayView::Clipping)};
    s.options = {2, false, true, true};
    return doc;
}

// Every leaf of `j` as "a.b[2].c" -> value.
void leaves(const json& j, const std::string& prefix, std::map<std::string, json>& out)
{
    if (j.is_object() && !j.empty()) {
        for (const auto& [key, value] : j.items())
            leaves(value, prefix.empty() ? key : prefix + "." + key, out);
    } else if (j.is_array() && !j.empty() && (j[0].is_object() || j[0].is_array())) {
        for (size_t i = 0; i < j.size(); ++i)
            leaves(j[i], prefix + "[" + std::to_string(i) + "]", out);
    } else {
        out[prefix] = j;
    }
}

// An error must start with the file's path and say something after it.
bool namesTheFile(const std::string& error, const std::string& path)
{
    return error.rfind(path + ": ", 0) == 0 && error.size() > path.size() + 2;
}

constexpr const char* kHeader = R"("schemaVersion": 1, "kind": "lookbench-look")";

json minimalLook()
{
    return json::parse(std::string("{") + kHeader + "}");
}

} // namespace

class LookFileTest : public QObject {
    Q_OBJECT
private slots:
    void roundTripKeepsEveryField()
    {
        test::TempDir dir;
        const LookDocument full = fullLook(dir.path());
        const std::string file = dir.file("look.lookbench");
        QCOMPARE(saveLook(full, file), std::string());
        std::string error;
        const auto back = loadLook(file, &error);
        QVERIFY2(back, error.c_str());
        const SceneDescription& a = full.scene;
        const SceneDescription& b = back->scene;
        QVERIFY(b.environment == a.environment);
        QVERIFY(b.light == a.light);
        QVERIFY(b.extraLights == a.extraLights);
        QVERIFY(b.objects.sphereTransform == a.objects.sphereTransform);
        QVERIFY(b.objects.planeTransform == a.objects.planeTransform);
        QVERIFY(b.objects.modelTransform == a.objects.modelTransform);
        QVERIFY(b.objects == a.objects);
        QVERIFY(b.camera == a.camera);
        QVERIFY(b.display == a.display);
        for (size_t i = 0; i < 3; ++i)
            QVERIFY2(b.compare.otherPanes[i] == a.compare.otherPanes[i], std::to_string(i).c_str());
        QVERIFY(b.compare == a.compare);
        QVERIFY(b.options == a.options);
        QCOMPARE(back->materialPath, full.materialPath);
        QCOMPARE(back->ocioConfigPath, full.ocioConfigPath);
        // Equal overall, except the material, which is the material document's.
        QVERIFY(b.material == Material{});
        SceneDescription expected = a;
        expected.material = Material{};
        QVERIFY(b == expected);
        QVERIFY(back->sameContent(full));
        QCOMPARE(back->sourcePath, fs::path(file));
        // The output is a fixed point: saving what was read gives the same bytes.
        QCOMPARE(saveLook(*back, dir.file("again.lookbench")), std::string());
        QCOMPARE(readAll(dir.file("again.lookbench")), readAll(file));
    }

    void everyWrittenFieldWasOffItsDefault()
    {
        // Guards the round trip above: a field the full look left at its default would prove nothing.
        std::map<std::string, json> defaults, full;
        leaves(json::parse(lookToJson(LookDocument{}, "/x")), "", defaults);
        leaves(json::parse(lookToJson(fullLook("/x"), "/x")), "", full);
        QVERIFY(defaults.size() > 60);
        for (const auto& [key, value] : defaults) {
            if (key == "schemaVersion" || key == "kind" || key == "extraLights") // none by default
                continue;
            QVERIFY2(full.count(key), key.c_str());
            QVERIFY2(full[key] != value, key.c_str());
        }
        QVERIFY2(full.count("extraLights[1].intensity"), "extra lights are written");
    }

    void writesTheDocumentedLayout()
    {
        const json j = json::parse(lookToJson(fullLook("/p"), "/p"));
        QVERIFY2(j["schemaVersion"] == json(1) && j["kind"] == json("lookbench-look"), j.dump().c_str());
        QVERIFY2(j["material"] == json("materials/gold.json"), j.dump().c_str());
        QVERIFY2(j["environment"]["background"] == json("solid-color"), j.dump().c_str());
        QVERIFY2(j["display"]["tonemapper"] == json("agx"), j.dump().c_str());
        QVERIFY2(j["display"]["encoding"] == json("ocio"), j.dump().c_str());
        QVERIFY2(j["display"]["view"] == json("false-colour"), j.dump().c_str());
        QVERIFY2(j["display"]["ocioConfig"] == json("ocio/config.ocio"), j.dump().c_str());
        QVERIFY2(j["compare"]["mode"] == json("quad"), j.dump().c_str());
        QVERIFY2(j["compare"]["otherPanes"][1]["tonemapper"] == json("hable"), j.dump().c_str());
        QVERIFY2(j["camera"]["fovYDegrees"] == json(65), j.dump().c_str());
        QVERIFY2(j["camera"]["nearPlane"] == json(0.01), j.dump().c_str()); // shortest form, not 0.00999999977
        for (const char* key : {"environment", "camera", "light", "extraLights", "objects", "display", "compare",
                                "options"})
            QVERIFY2(j.contains(key), key);
        QVERIFY2(!j.contains("roughness") && !j.contains("baseColor"), "the material is not in the look");
    }

    void missingKeysTakeTheDefaults()
    {
        std::string error;
        auto doc = parseLook(minimalLook().dump(), "/tmp/x/look.lookbench", &error);
        QVERIFY2(doc, error.c_str());
        QVERIFY(doc->scene == SceneDescription{});
        QCOMPARE(doc->materialPath, std::string());
        QCOMPARE(doc->ocioConfigPath, std::string());
        QVERIFY(doc->unknownFields.empty());

        // A partial section changes only what it names.
        json partial = minimalLook();
        partial["camera"] = {{"yawDegrees", 30}};
        partial["objects"] = {{"planeTransform", {{"scale", {2, 2, 2}}}}};
        partial["compare"] = {{"otherPanes", json::array({json::object(), {{"exposureEV", -2}}})}};
        doc = parseLook(partial.dump(), "/tmp/x/look.lookbench", &error);
        QVERIFY2(doc, error.c_str());
        SceneDescription expected;
        expected.camera.yawDegrees = 30.0f;
        expected.objects.planeTransform.scale = glm::vec3(2.0f);
        expected.compare.otherPanes[1].exposureEV = -2.0f;
        QVERIFY(doc->scene == expected);
        QVERIFY2(doc->unknownFields.empty(), doc->unknownFields.dump().c_str());
    }

    void unknownKeysAreKeptAndWrittenBack()
    {
        test::TempDir dir;
        json j = json::parse(lookToJson(fullLook(dir.path()), dir.path()));
        j["author"] = {{"name", "someone"}, {"tags", {"a", "b"}}};
        j["camera"]["lens"] = "50mm";
        j["objects"]["modelTransform"]["pivot"] = {0, 1, 0};
        j["extraLights"][1]["shadow"] = true;
        j["compare"]["otherPanes"][2]["label"] = "C";
        j["newSection"] = {{"deep", {{"er", json::array({1, 2, 3})}}}};
        test::writeTextFile(dir.file("a.lookbench"), j.dump(2));
        std::string error;
        const auto doc = loadLook(dir.file("a.lookbench"), &error);
        QVERIFY2(doc, error.c_str());
        // Only what this build does not read is left in unknownFields.
        const json expected = json::parse(R"({
            "author": {"name": "someone", "tags": ["a", "b"]}, "camera": {"lens": "50mm"},
            "objects": {"modelTransform": {"pivot": [0, 1, 0]}},
            "extraLights": [{}, {"shadow": true}],
            "compare": {"otherPanes": [{}, {}, {"label": "C"}]},
            "newSection": {"deep": {"er": [1, 2, 3]}}})");
        QVERIFY2(doc->unknownFields == expected, doc->unknownFields.dump().c_str());
        QVERIFY(doc->sameContent(*doc));
        QCOMPARE(saveLook(*doc, dir.file("b.lookbench")), std::string());
        const json saved = json::parse(readAll(dir.file("b.lookbench")));
        QVERIFY2(saved["author"]["tags"][1] == json("b"), saved.dump().c_str());
        QVERIFY2(saved["camera"]["lens"] == json("50mm") && saved["camera"]["yawDegrees"] == json(135),
                 saved.dump().c_str());
        QVERIFY2(saved["objects"]["modelTransform"]["pivot"] == json({0, 1, 0}), saved.dump().c_str());
        QVERIFY2(saved["extraLights"][1]["shadow"] == json(true), saved.dump().c_str());
        QVERIFY2(saved["compare"]["otherPanes"][2]["label"] == json("C"), saved.dump().c_str());
        QVERIFY2(saved["newSection"] == j["newSection"], saved.dump().c_str());
    }

    void pathsAreRelativeInsideTheFolderAndAbsoluteOutside()
    {
        test::TempDir dir, elsewhere;
        LookDocument doc;
        doc.materialPath = dir.file("gold.json");
        doc.scene.environment.hdriPath = dir.file("hdri/sky.exr");
        doc.scene.objects.modelPath = elsewhere.file("models/teapot.glb");
        doc.ocioConfigPath = "/usr/share/lookbench-test/config.ocio";
        QCOMPARE(saveLook(doc, dir.file("look.lookbench")), std::string());
        json saved = json::parse(readAll(dir.file("look.lookbench")));
        QVERIFY2(saved["material"] == json("gold.json"), saved.dump().c_str());
        QVERIFY2(saved["environment"]["hdriPath"] == json("hdri/sky.exr"), saved.dump().c_str());
        QVERIFY2(saved["objects"]["modelPath"] == json(elsewhere.file("models/teapot.glb")), saved.dump().c_str());
        QVERIFY2(saved["display"]["ocioConfig"] == json("/usr/share/lookbench-test/config.ocio"), saved.dump().c_str());
        // Read back, relative paths resolve against the look's folder.
        std::string error;
        auto back = loadLook(dir.file("look.lookbench"), &error);
        QVERIFY2(back, error.c_str());
        QVERIFY(back->sameContent(doc));

        // Saved one folder down, what was beside the look is now above it: absolute.
        fs::create_directories(dir.file("looks"));
        QCOMPARE(saveLook(*back, dir.file("looks/moved.lookbench")), std::string());
        saved = json::parse(readAll(dir.file("looks/moved.lookbench")));
        QVERIFY2(saved["material"] == json(dir.file("gold.json")), saved.dump().c_str());
        back = loadLook(dir.file("looks/moved.lookbench"), &error);
        QVERIFY2(back, error.c_str());
        QVERIFY(back->sameContent(doc)); // the same absolute files

        // A hand-written "../" path resolves too, lexically normalised.
        json j = minimalLook();
        j["material"] = "../shared/./m.json";
        j["environment"] = {{"hdriPath", ""}};
        back = parseLook(j.dump(), "/projects/a/look.lookbench", &error);
        QVERIFY2(back, error.c_str());
        QCOMPARE(back->materialPath, std::string("/projects/shared/m.json"));
        QCOMPARE(back->scene.environment.hdriPath, std::string()); // "" stays the built-in HDRI
    }

    void malformedFieldsAreRefusedByKeyPath_data()
    {
        QTest::addColumn<QString>("patch"); // merged into a valid look (top-level keys replaced)
        QTest::addColumn<QString>("field"); // must appear in the error as ": <field>: "
        QTest::addColumn<QString>("reason"); // part of the reason
        QTest::addRow("fov out of range") << R"({"camera": {"fovYDegrees": 500}})" << "camera.fovYDegrees"
                                          << "must be in [1, 179], got 500";
        QTest::addRow("fov string") << R"({"camera": {"fovYDegrees": "40"}})" << "camera.fovYDegrees"
                                    << "expected a number, got a string";
        QTest::addRow("fov null") << R"({"camera": {"fovYDegrees": null}})" << "camera.fovYDegrees" << "null";
        QTest::addRow("distance zero") << R"({"camera": {"distance": 0}})" << "camera.distance" << "got 0";
        QTest::addRow("pitch 90") << R"({"camera": {"pitchDegrees": 90}})" << "camera.pitchDegrees" << "got 90";
        QTest::addRow("near beyond far") << R"({"camera": {"nearPlane": 10, "farPlane": 5}})" << "camera.farPlane"
                                         << "must be greater than nearPlane (10), got 5";
        QTest::addRow("target short") << R"({"camera": {"target": [0, 0]}})" << "camera.target"
                                      << "an array of 2";
        QTest::addRow("target huge") << R"({"camera": {"target": [0, 0, 1e300]}})" << "camera.target[2]"
                                     << "must be in";
        QTest::addRow("camera array") << R"({"camera": []})" << "camera" << "expected an object, got an array";
        QTest::addRow("hdri number") << R"({"environment": {"hdriPath": 3}})" << "environment.hdriPath"
                                     << "expected a string";
        QTest::addRow("hdri NUL") << "{\"environment\": {\"hdriPath\": \"a\\u0000b.exr\"}}" << "environment.hdriPath"
                                  << "NUL";
        QTest::addRow("background unknown") << R"({"environment": {"background": "sky"}})" << "environment.background"
                                            << R"(unknown value "sky" (expected environment, blurred-environment or solid-color))";
        QTest::addRow("background colour negative") << R"({"environment": {"backgroundColor": [0, -1, 0]}})"
                                                    << "environment.backgroundColor[1]" << "got -1";
        QTest::addRow("blur above 1") << R"({"environment": {"backgroundBlurRoughness": 1.5}})"
                                      << "environment.backgroundBlurRoughness" << "got 1.5";
        QTest::addRow("light enabled number") << R"({"light": {"enabled": 1}})" << "light.enabled"
                                              << "expected a boolean";
        QTest::addRow("light intensity negative") << R"({"light": {"intensity": -5}})" << "light.intensity"
                                                  << "got -5";
        QTest::addRow("extra lights object") << R"({"extraLights": {}})" << "extraLights" << "expected an array";
        QTest::addRow("extra light string") << R"({"extraLights": [{}, "x"]})" << "extraLights[1]"
                                            << "expected an object";
        QTest::addRow("extra light colour") << R"({"extraLights": [{"color": [1, 1, 2000]}]})"
                                            << "extraLights[0].color[2]" << "must be in";
        QTest::addRow("too many extra lights") << R"({"extraLights": [{}, {}, {}, {}]})" << "extraLights"
                                               << "at most 3 extra lights, got 4";
        QTest::addRow("scale zero") << R"({"objects": {"modelTransform": {"scale": [1, 0, 1]}}})"
                                    << "objects.modelTransform.scale[1]" << "got 0";
        QTest::addRow("show sphere string") << R"({"objects": {"showSphere": "yes"}})" << "objects.showSphere"
                                            << "expected a boolean";
        QTest::addRow("model path array") << R"({"objects": {"modelPath": ["a.glb"]}})" << "objects.modelPath"
                                          << "expected a string";
        QTest::addRow("tonemapper unknown") << R"({"display": {"tonemapper": "sepia"}})" << "display.tonemapper"
                                            << R"(unknown tonemapper "sepia" (expected linear, reinhard)";
        QTest::addRow("encoding unknown") << R"({"display": {"encoding": "rec709"}})" << "display.encoding"
                                          << "expected srgb, gamma or ocio";
        QTest::addRow("gamma out of range") << R"({"display": {"gamma": 9}})" << "display.gamma" << "got 9";
        QTest::addRow("exposure out of range") << R"({"display": {"exposureEV": 31}})" << "display.exposureEV"
                                               << "got 31";
        QTest::addRow("view unknown") << R"({"display": {"view": "zebra"}})" << "display.view" << "zebra";
        QTest::addRow("ocio config number") << R"({"display": {"ocioConfig": 1}})" << "display.ocioConfig"
                                            << "expected a string";
        QTest::addRow("compare mode unknown") << R"({"compare": {"mode": "split"}})" << "compare.mode"
                                              << "expected off, wipe or quad";
        QTest::addRow("divider above 1") << R"({"compare": {"divider": 2}})" << "compare.divider" << "got 2";
        QTest::addRow("four panes") << R"({"compare": {"otherPanes": [{}, {}, {}, {}]}})" << "compare.otherPanes"
                                    << "at most 3 panes";
        QTest::addRow("pane tonemapper") << R"({"compare": {"otherPanes": [{}, {"tonemapper": 2}]}})"
                                         << "compare.otherPanes[1].tonemapper" << "expected a string";
        QTest::addRow("msaa 3") << R"({"options": {"msaaSamples": 3}})" << "options.msaaSamples"
                                << "must be 1, 2, 4 or 8, got 3";
        QTest::addRow("msaa 16") << R"({"options": {"msaaSamples": 16}})" << "options.msaaSamples" << "got 16";
        QTest::addRow("msaa float") << R"({"options": {"msaaSamples": 4.5}})" << "options.msaaSamples"
                                    << "expected an integer";
        QTest::addRow("msaa beyond 64 bits") << R"({"options": {"msaaSamples": 1e30}})" << "options.msaaSamples"
                                             << "beyond 64 bits";
        QTest::addRow("material number") << R"({"material": 7})" << "material" << "expected a string";
        QTest::addRow("version string") << R"({"schemaVersion": "1"})" << "schemaVersion" << "expected an integer";
        QTest::addRow("version zero") << R"({"schemaVersion": 0})" << "schemaVersion" << "at least 1";
        QTest::addRow("newer version") << R"({"schemaVersion": 2})" << "schemaVersion"
                                       << "version 2 is newer than this Lookbench reads (up to 1); update Lookbench";
        QTest::addRow("kind of a material") << R"({"kind": "lookbench-material"})" << "kind" << "is not a look";
        QTest::addRow("kind number") << R"({"kind": 1})" << "kind" << "expected a string";
    }
    void malformedFieldsAreRefusedByKeyPath()
    {
        QFETCH(QString, patch);
        QFETCH(QString, field);
        QFETCH(QString, reason);
        json doc = json::parse(lookToJson(LookDocument{}, "/x"));
        const json changes = json::parse(patch.toStdString());
        for (const auto& [key, value] : changes.items()) {
            if (value.is_object() && doc[key].is_object())
                doc[key].update(value); // not merge_patch: that drops null values
            else
                doc[key] = value;
        }
        std::string error;
        QVERIFY(!parseLook(doc.dump(), "/some/where/look.lookbench", &error));
        const std::string expected = "/some/where/look.lookbench: " + field.toStdString() + ": ";
        QVERIFY2(error.rfind(expected, 0) == 0, error.c_str());
        QVERIFY2(error.find(reason.toStdString(), expected.size()) != std::string::npos, error.c_str());
    }

    void documentLevelErrorsNameTheFile()
    {
        std::string error;
        // Syntax: line and column of the stray 'x'.
        QVERIFY(!parseLook(std::string("{\n  ") + kHeader + ",\n  \"camera\": {x}\n}", "broken.lookbench", &error));
        QVERIFY2(error.find("broken.lookbench: line 3, column 14: syntax error") == 0, error.c_str());
        QVERIFY(!parseLook("{\"schemaVersion\": 1,", "cut.lookbench", &error));
        QVERIFY2(error.find("cut.lookbench: line 1, column") == 0, error.c_str());
        // A number beyond the double range would be Inf (NaN after arithmetic): refused where it stands.
        QVERIFY(!parseLook(std::string("{") + kHeader + ",\n\"camera\": {\"distance\": 1e400}}", "inf.lookbench",
                           &error));
        QVERIFY2(error.find("inf.lookbench: line 2, column 24: the number 1e400 is outside the range of a double") == 0,
                 error.c_str());
        // Not an object.
        QVERIFY(!parseLook("[1, 2]", "array.lookbench", &error));
        QVERIFY2(error.find("array.lookbench: (document): expected a JSON object, got an array") == 0, error.c_str());
        // Deep nesting, refused before the parse.
        std::string deep = std::string("{") + kHeader + ", \"x\": ";
        for (int i = 0; i < 300; ++i)
            deep += "[";
        QVERIFY(!parseLook(deep, "deep.lookbench", &error));
        QVERIFY2(error.find("deep.lookbench: the JSON nests 301 levels deep, more than the limit of 128") == 0,
                 error.c_str());
        // Required keys.
        QVERIFY(!parseLook(R"({"kind": "lookbench-look"})", "v.lookbench", &error));
        QVERIFY2(error.find("v.lookbench: schemaVersion: missing") == 0, error.c_str());
        QVERIFY(!parseLook(R"({"schemaVersion": 1, "name": "Gold", "metallic": 1})", "gold.json", &error));
        QVERIFY2(error.find("gold.json: kind: missing") == 0, error.c_str());
        // A NUL byte.
        QVERIFY(!parseLook(std::string("{") + kHeader + std::string(1, '\0') + "}", "nul.lookbench", &error));
        QVERIFY2(error.find("nul.lookbench: line 1, column") == 0, error.c_str());
    }

    void fileErrorsNameTheFile()
    {
        std::string error;
        QVERIFY(!loadLook("/nonexistent/folder/look.lookbench", &error));
        QCOMPARE(error, std::string("/nonexistent/folder/look.lookbench: file not found"));
        test::TempDir dir;
        QVERIFY(!loadLook(dir.path(), &error));
        QCOMPARE(error, dir.path() + ": is a folder, not a file");
        // Saving into a missing folder names the target.
        error = saveLook(LookDocument{}, dir.file("no/such/look.lookbench"));
        QVERIFY2(error.rfind(dir.file("no/such/look.lookbench") + ": ", 0) == 0, error.c_str());
    }

    void aLookTheReaderWouldRefuseIsNotSaved()
    {
        test::TempDir dir;
        const std::string target = dir.file("look.lookbench");
        QCOMPARE(saveLook(LookDocument{}, target), std::string());
        const std::string before = readAll(target);
        LookDocument bad;
        bad.scene.camera.fovYDegrees = 500.0f;
        std::string error = saveLook(bad, target);
        QVERIFY2(error.rfind(target + ": camera.fovYDegrees: must be in [1, 179], got 500", 0) == 0, error.c_str());
        bad = LookDocument{};
        bad.scene.light.intensity = std::numeric_limits<float>::quiet_NaN();
        error = saveLook(bad, target);
        QVERIFY2(error.rfind(target + ": light.intensity: ", 0) == 0, error.c_str());
        bad = LookDocument{};
        bad.scene.extraLights.resize(kMaxExtraPointLights + 1);
        error = saveLook(bad, target);
        QVERIFY2(error.rfind(target + ": extraLights: ", 0) == 0, error.c_str());
        QCOMPARE(readAll(target), before); // untouched, and no temporary left beside it
        QCOMPARE(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()), 1L);
    }

    void lookFileExtension()
    {
        QVERIFY(hasLookFileExtension("a/b/studio.lookbench"));
        QVERIFY(hasLookFileExtension("STUDIO.LOOKBENCH"));
        QVERIFY(!hasLookFileExtension("gold.json"));
        QVERIFY(!hasLookFileExtension("lookbench"));
    }

    void fuzzNeverCrashes()
    {
        const std::string source = "/fuzz/look.lookbench";
        json withUnknowns = json::parse(lookToJson(fullLook("/fuzz"), "/fuzz"));
        withUnknowns["author"] = {{"tags", {"x", "y"}}};
        const std::string valid = withUnknowns.dump(1);
        auto check = [&](const std::string& bytes, int& loaded) {
            std::string error;
            const auto doc = parseLook(bytes, source, &error);
            if (!doc) {
                QVERIFY2(namesTheFile(error, source), error.c_str());
                return;
            }
            ++loaded;
            // What loads is in range, and writes and reads back to the same look.
            QVERIFY(std::isfinite(doc->scene.camera.fovYDegrees) && doc->scene.camera.fovYDegrees >= 1.0f);
            QVERIFY(doc->scene.camera.nearPlane < doc->scene.camera.farPlane);
            QVERIFY(doc->scene.extraLights.size() <= size_t(kMaxExtraPointLights));
            const auto again = parseLook(lookToJson(*doc, "/fuzz"), source, &error);
            QVERIFY2(again && again->sameContent(*doc), error.c_str());
        };
        // Every truncation: only the whole file (and cuts in its trailing white space) loads.
        int loaded = 0;
        for (size_t n = 0; n < valid.size(); ++n) {
            check(valid.substr(0, n), loaded);
            if (QTest::currentTestFailed())
                QFAIL(("truncated at byte " + std::to_string(n)).c_str());
        }
        QCOMPARE(loaded, 0);
        // Seeded byte flips, overwrites with JSON's own punctuation, and deletions.
        std::mt19937 rng(20261218);
        static const char edges[] = {'\0', '\xff', '9', '-', '"', '{', '}', '[', ']', ':', ',', 'e', '.'};
        const int runs = 20000;
        loaded = 0;
        for (int i = 0; i < runs; ++i) {
            std::string bytes = valid;
            for (int k = 1 + int(rng() % 3); k > 0; --k) {
                const size_t at = rng() % bytes.size();
                switch (rng() % 3) {
                case 0: bytes[at] = char(bytes[at] ^ char(1u << (rng() % 8))); break;
                case 1: bytes[at] = edges[rng() % sizeof edges]; break;
                default: bytes.erase(at, 1 + rng() % 8); break;
                }
                if (bytes.empty())
                    bytes = "{";
            }
            check(bytes, loaded);
            if (QTest::currentTestFailed())
                QFAIL(("mutation " + std::to_string(i)).c_str());
        }
        std::printf("fuzz look file: %zu truncations refused; %d mutations, %d loaded, %d refused\n", valid.size(),
                    runs, loaded, runs - loaded);
        QVERIFY(loaded > 0 && loaded < runs);
    }
};

QTEST_GUILESS_MAIN(LookFileTest)
#include "test_look_file.moc"
