// `lookbench export` and `lookbench import` as a script runs them: a built-in preset out to glTF, an
// archive and a folder and back in renders the same image with the same texture bytes; a file with
// several materials asks which; bad inputs exit 1 naming the file and leave nothing behind.
#include "support/test_support.h"

#include <QTest>

#include <zip.h>

#include <filesystem>

using namespace lookbench;
using namespace lookbench::test;
namespace fs = std::filesystem;

namespace {
QString q(const std::string& s)
{
    return QString::fromStdString(s);
}


// The rendered PNG's bytes ("" when the render failed).
std::string render(const std::string& material, const std::string& out)
{
    const ProcessResult r = runLookbench({"render", "--material", q(material), "--out", q(out), "--size", "96x72",
                                          "--samples", "1"});
    return r.exitCode == 0 ? readFileBytes(out) : std::string();
}

int entriesIn(const fs::path& dir)
{
    int n = 0;
    std::error_code ec;
    for ([[maybe_unused]] const auto& e : fs::recursive_directory_iterator(dir, ec))
        ++n;
    return n;
}
} // namespace

class ExchangeCliTest : public QObject {
    Q_OBJECT
private slots:
    void gltfRoundTripRendersTheSame()
    {
        TempDir dir;
        const std::string bricks = builtInPresetJson("bricks"); // four maps, parallax: the richest preset
        QVERIFY(!bricks.empty());
        const ProcessResult out = runLookbench({"export", "--material", q(bricks), "--to", q(dir.file("b.gltf"))});
        QVERIFY2(out.exitCode == 0, qPrintable(out.err));
        QVERIFY(fs::exists(dir.file("b.bin")));
        const ProcessResult in = runLookbench({"import", q(dir.file("b.gltf")), "--out", q(dir.file("imported"))});
        QVERIFY2(in.exitCode == 0, qPrintable(in.err));
        QVERIFY2(in.out.contains("bricks.json"), qPrintable(in.out));
        const std::string original = render(bricks, dir.file("original.png"));
        QVERIFY(!original.empty());
        QVERIFY(render(dir.file("imported/bricks.json"), dir.file("round_trip.png")) == original);
        // No staging folder is left in the destination.
        for (const auto& e : fs::directory_iterator(dir.file("imported")))
            QVERIFY2(e.path().filename().string().rfind(".lookbench-import", 0) != 0, e.path().c_str());
    }

    void glbIsOneFileAndRoundTripsTheSame()
    {
        TempDir dir;
        const std::string bricks = builtInPresetJson("bricks"); // four maps: the height map travels too
        fs::create_directories(dir.file("glb"));
        const ProcessResult out = runLookbench({"export", "--material", q(bricks), "--to", q(dir.file("glb/b.glb"))});
        QVERIFY2(out.exitCode == 0, qPrintable(out.err));
        QCOMPARE(entriesIn(dir.file("glb")), 1); // no .bin, no textures beside it
        const std::string glb = readFileBytes(dir.file("glb/b.glb"));
        QVERIFY(glb.size() > 12 && glb.compare(0, 4, "glTF") == 0);
        // Every texture is inside, byte for byte (PNG files are embedded as they are).
        const fs::path presetFolder = fs::path(bricks).parent_path();
        for (const char* name : {"albedo.png", "orm.png", "normal.png", "height.png"}) {
            const std::string texture = readFileBytes((presetFolder / name).string());
            QVERIFY2(!texture.empty() && glb.find(texture) != std::string::npos, name);
        }
        const ProcessResult in = runLookbench({"import", q(dir.file("glb/b.glb")), "--out", q(dir.file("imported"))});
        QVERIFY2(in.exitCode == 0, qPrintable(in.err));
        const std::string json = readFileBytes(dir.file("imported/bricks.json"));
        QVERIFY2(json.find("\"height\"") != std::string::npos, json.c_str());
        const std::string original = render(bricks, dir.file("original.png"));
        QVERIFY(!original.empty());
        QVERIFY(render(dir.file("imported/bricks.json"), dir.file("round_trip.png")) == original);
    }

    void materialXExportWritesOpenPbrWithTexturesBeside()
    {
        TempDir dir;
        const std::string bricks = builtInPresetJson("bricks");
        fs::create_directories(dir.file("mx"));
        const ProcessResult out =
            runLookbench({"export", "--material", q(bricks), "--to", q(dir.file("mx/bricks.mtlx"))});
        QVERIFY2(out.exitCode == 0, qPrintable(out.err));
        // What MaterialX has no input for is listed, one note a line.
        for (const char* kept : {"note: parallaxScale = 0.025", "note: parallaxShadows = true", "note: textures.height",
                                 "note: aoStrength", "note: specularOcclusion"})
            QVERIFY2(out.out.contains(kept), qPrintable(out.out));
        const std::string mtlx = readFileBytes(dir.file("mx/bricks.mtlx"));
        for (const char* piece :
             {R"(<materialx version="1.39")", R"(<open_pbr_surface name="SR_Bricks" type="surfaceshader")",
              R"(<surfacematerial name="Bricks" type="material" )", R"( lookbench_parallaxScale="0.025")",
              R"(<input name="file" type="filename" value="bricks_baseColor.png" colorspace="srgb_texture" />)",
              R"(<input name="file" type="filename" value="bricks_orm.png" colorspace="raw" />)",
              R"(<input name="index" type="integer" value="1" />)", R"(<normalmap name="N_normal_map")",
              R"(<input name="geometry_normal" type="vector3" nodename="N_normal_map" />)",
              R"(lookbench_heightTexture="bricks_height.png")"})
            QVERIFY2(mtlx.find(piece) != std::string::npos, piece);
        const fs::path presetFolder = fs::path(bricks).parent_path();
        for (const auto& [copy, source] : {std::pair{"bricks_baseColor.png", "albedo.png"},
                                           {"bricks_orm.png", "orm.png"},
                                           {"bricks_normal.png", "normal.png"},
                                           {"bricks_height.png", "height.png"}})
            QVERIFY2(readFileBytes(dir.file(std::string("mx/") + copy)) ==
                         readFileBytes((presetFolder / source).string()),
                     copy);
    }

    void materialXCarriesTilingDirectXNormalsAndTransmission()
    {
        TempDir dir;
        const fs::path presetFolder = fs::path(builtInPresetJson("bricks")).parent_path();
        writeTextFile(
            dir.file("m.json"),
            R"({"schemaVersion": 1, "name": "Tiled glass 2", "uvTiling": [2, 3], "uvOffset": [0.5, 0.25],)"
            R"("transmission": 0.8, "ior": 1.45, "emissiveColor": [1, 0.5, 0], "emissiveStrength": 4,)"
            R"("normalConvention": "directx", "textures": {"normal": {"path": ")" +
                (presetFolder / "normal.png").string() + R"(", "colorSpace": "raw"}, "emissive": {"path": ")" +
                (presetFolder / "albedo.png").string() + R"(", "colorSpace": "ocio", "ocioColorSpace": "ACEScg"}}})");
        const ProcessResult out =
            runLookbench({"export", "--material", q(dir.file("m.json")), "--to", q(dir.file("m.mtlx"))});
        QVERIFY2(out.exitCode == 0, qPrintable(out.err));
        const std::string mtlx = readFileBytes(dir.file("m.mtlx"));
        for (const char* piece :
             {R"(<surfacematerial name="Tiled_glass_2")", R"(<input name="in2" type="vector2" value="2.0, 3.0" />)",
              R"(<input name="in2" type="vector2" value="0.5, 0.25" />)",
              R"(<input name="texcoord" type="vector2" nodename="N_uv_transformed" />)",
              R"(<input name="in2" type="vector3" value="1, -1, 1" />)",
              R"(<input name="transmission_weight" type="float" value="0.8" />)",
              R"(<input name="specular_ior" type="float" value="1.45" />)",
              R"(<input name="emission_luminance" type="float" value="4.0" />)",
              R"(<input name="in2" type="color3" value="1.0, 0.5, 0.0" />)", R"(colorspace="acescg")",
              R"(<input name="transmission_color" type="color3" value="0.8, 0.8, 0.8" />)"})
            QVERIFY2(mtlx.find(piece) != std::string::npos, piece);
    }

    void archiveWithALinkOrAbsolutePathExtractsNothing()
    {
        TempDir dir;
        const std::string json = R"({"schemaVersion":1,"name":"Linked"})", target = "/etc/passwd", payload = "x";
        for (const char* kind : {"link", "absolute"}) {
            const std::string zipPath = dir.file(std::string(kind) + ".zip");
            int code = 0;
            zip_t* z = zip_open(zipPath.c_str(), ZIP_CREATE | ZIP_TRUNCATE, &code);
            QVERIFY(z);
            zip_file_add(z, "material.json", zip_source_buffer(z, json.data(), json.size(), 0), 0);
            if (std::string(kind) == "link") {
                const zip_int64_t i =
                    zip_file_add(z, "textures/a.png", zip_source_buffer(z, target.data(), target.size(), 0), 0);
                zip_file_set_external_attributes(z, zip_uint64_t(i), 0, ZIP_OPSYS_UNIX, 0120777u << 16);
            } else {
                zip_file_add(z, "/tmp/lookbench-absolute.txt", zip_source_buffer(z, payload.data(), payload.size(), 0),
                             0);
            }
            QCOMPARE(zip_close(z), 0);
            const ProcessResult r = runLookbench({"import", q(zipPath), "--out", q(dir.file(kind))});
            QCOMPARE(r.exitCode, 1);
            QVERIFY2(r.err.contains(q(zipPath)) && r.err.contains("refused"), qPrintable(r.err));
            QVERIFY2(r.err.contains(std::string(kind) == "link" ? "symbolic link" : "outside"), qPrintable(r.err));
            QCOMPARE(entriesIn(dir.file(kind)), 0);
        }
        QVERIFY(!fs::exists("/tmp/lookbench-absolute.txt"));
    }

    void archiveAndFolderRoundTripsKeepTextureBytes()
    {
        TempDir dir;
        const std::string bricks = builtInPresetJson("bricks");
        const fs::path presetFolder = fs::path(bricks).parent_path();
        for (const char* to : {"b.zip", "folder"}) {
            const ProcessResult out = runLookbench({"export", "--material", q(bricks), "--to", q(dir.file(to))});
            QVERIFY2(out.exitCode == 0, qPrintable(out.err));
        }
        QVERIFY(fs::exists(dir.file("folder/material.json")));
        const ProcessResult in = runLookbench({"import", q(dir.file("b.zip")), "--out", q(dir.file("imported"))});
        QVERIFY2(in.exitCode == 0, qPrintable(in.err));
        int compared = 0;
        for (const auto& e : fs::directory_iterator(dir.file("imported/bricks_textures"))) {
            const std::string name = e.path().filename().string();
            const std::string folderCopy = readFileBytes(dir.file("folder/textures/" + name));
            QVERIFY2(!folderCopy.empty(), name.c_str());
            QVERIFY2(readFileBytes(e.path().string()) == folderCopy, name.c_str());
            ++compared;
        }
        QCOMPARE(compared, 4);
        QVERIFY(render(dir.file("imported/bricks.json"), dir.file("a.png")) == render(bricks, dir.file("b.png")));
    }

    void severalMaterialsAskWhichOne()
    {
        TempDir dir;
        writeTextFile(dir.file("two.gltf"),
                      R"({"asset":{"version":"2.0"},"materials":[{"name":"Rubber","pbrMetallicRoughness":)"
                      R"({"roughnessFactor":0.9}},{"name":"Chrome","pbrMetallicRoughness":{"metallicFactor":1.0,)"
                      R"("roughnessFactor":0.05}}]})");
        const ProcessResult ask = runLookbench({"import", q(dir.file("two.gltf")), "--out", q(dir.file("out"))});
        QCOMPARE(ask.exitCode, 1);
        QVERIFY2(ask.err.contains("2 materials") && ask.err.contains("0 \"Rubber\"") && ask.err.contains("1 \"Chrome\"") &&
                     ask.err.contains("--material-index"),
                 qPrintable(ask.err));
        QCOMPARE(entriesIn(dir.file("out")), 0);
        const ProcessResult chosen =
            runLookbench({"import", q(dir.file("two.gltf")), "--out", q(dir.file("out")), "--material-index", "1"});
        QVERIFY2(chosen.exitCode == 0, qPrintable(chosen.err));
        const std::string json = readFileBytes(dir.file("out/chrome.json"));
        QVERIFY2(json.find("\"metallic\": 1") != std::string::npos, json.c_str());
        const ProcessResult outOfRange =
            runLookbench({"import", q(dir.file("two.gltf")), "--out", q(dir.file("out")), "--material-index", "2"});
        QCOMPARE(outOfRange.exitCode, 1);
        QVERIFY2(outOfRange.err.contains("--material-index"), qPrintable(outOfRange.err));
    }

    void archiveEscapingTheFolderIsRefused()
    {
        TempDir dir;
        const std::string zipPath = dir.file("evil.zip");
        int code = 0;
        zip_t* z = zip_open(zipPath.c_str(), ZIP_CREATE | ZIP_TRUNCATE, &code);
        QVERIFY(z);
        const std::string json = R"({"schemaVersion":1,"name":"Evil"})";
        const std::string payload = "x";
        zip_file_add(z, "material.json", zip_source_buffer(z, json.data(), json.size(), 0), 0);
        zip_file_add(z, "../../escaped.txt", zip_source_buffer(z, payload.data(), payload.size(), 0), 0);
        QCOMPARE(zip_close(z), 0);
        const ProcessResult r = runLookbench({"import", q(zipPath), "--out", q(dir.file("out/deep"))});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("outside"), qPrintable(r.err));
        QVERIFY(!fs::exists(dir.file("escaped.txt")) && !fs::exists(dir.file("out/escaped.txt")));
        QCOMPARE(entriesIn(dir.file("out/deep")), 0);
    }

    void badArgumentsNameTheProblem()
    {
        TempDir dir;
        const std::string gold = builtInPresetJson("gold");
        const ProcessResult mtlxLike = runLookbench({"export", "--material", q(gold), "--to", q(dir.file("g.obj"))});
        QCOMPARE(mtlxLike.exitCode, 1);
        QVERIFY2(mtlxLike.err.contains("g.obj") && mtlxLike.err.contains("unknown output type"), qPrintable(mtlxLike.err));
        const ProcessResult missing = runLookbench({"export", "--material", q(dir.file("none.json")), "--to",
                                                   q(dir.file("g.gltf"))});
        QCOMPARE(missing.exitCode, 1);
        QVERIFY2(missing.err.contains("none.json"), qPrintable(missing.err));
        QVERIFY(!fs::exists(dir.file("g.gltf")));
        const ProcessResult noOut = runLookbench({"import", q(dir.file("x.gltf"))});
        QCOMPARE(noOut.exitCode, 1);
        const ProcessResult wrongType = runLookbench({"import", q(gold), "--out", q(dir.file("o"))});
        QCOMPARE(wrongType.exitCode, 1);
        QVERIFY2(wrongType.err.contains("unknown input type"), qPrintable(wrongType.err));
        writeTextFile(dir.file("broken.gltf"), "{\"asset\": ");
        const ProcessResult broken = runLookbench({"import", q(dir.file("broken.gltf")), "--out", q(dir.file("o"))});
        QCOMPARE(broken.exitCode, 1);
        QVERIFY2(broken.err.contains("broken.gltf"), qPrintable(broken.err));

        // Shipped presets are never written, by an export either.
        const fs::path goldFolder = fs::path(gold).parent_path();
        const auto before = fs::last_write_time(gold);
        for (const char* name : {"material.json", "again.gltf", "sub"}) {
            const ProcessResult intoData = runLookbench({"export", "--material", q(gold), "--to", q((goldFolder / name).string())});
            QCOMPARE(intoData.exitCode, 1);
            QVERIFY2(intoData.err.contains("read-only"), qPrintable(intoData.err));
        }
        QVERIFY(!fs::exists(goldFolder / "again.gltf") && !fs::exists(goldFolder / "sub"));
        QVERIFY(fs::last_write_time(gold) == before);
    }
};

QTEST_GUILESS_MAIN(ExchangeCliTest)
#include "test_exchange_cli.moc"
