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
    }
};

QTEST_GUILESS_MAIN(ExchangeCliTest)
#include "test_exchange_cli.moc"
