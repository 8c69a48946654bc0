// `lookbench thumbnails` as a user runs it: one PNG per preset under the fixed rig (the built-in
// library by default, a folder with --presets), identical to what the renderer's golden test checks;
// bad inputs exit 1 naming the file, and a failed run writes nothing and leaves old files untouched.
#include "material/preset_library.h"
#include "support/test_support.h"

#include <QTest>

#include <cmath>
#include <filesystem>
#include <vector>

using namespace lookbench;
using namespace lookbench::test;
namespace fs = std::filesystem;

namespace {
using Png = ImageFile<std::uint8_t>;

int filesIn(const std::string& dir)
{
    int n = 0;
    std::error_code ec;
    for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir, ec))
        ++n;
    return n;
}

QString q(const std::string& s)
{
    return QString::fromStdString(s);
}
} // namespace

class ThumbnailsCliTest : public QObject {
    Q_OBJECT
private slots:
    void initTestCase()
    {
        qunsetenv("DISPLAY");
        qunsetenv("WAYLAND_DISPLAY");
    }

    void builtInLibraryMatchesTheGoldens()
    {
        std::string error;
        const auto presets = builtInPresets(&error);
        QVERIFY2(!presets.empty(), error.c_str());
        TempDir dir;
        const std::string out = dir.file("thumbs"); // created by the command
        const auto r = runLookbench({"thumbnails", q(out), "--size", "64"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QCOMPARE(filesIn(out), int(presets.size()));
        for (const PresetEntry& preset : presets) {
            const Png png = readImageBytes(out + "/" + preset.id + ".png");
            QCOMPARE(png.width, 64);
            QCOMPARE(png.height, 64);
            QCOMPARE(png.channels, 3);
            // Same rig, same renderer, same driver as the golden test: bit-identical on one machine
            // (the goldens may come from another driver, hence tests/renderer/test_thumbnails.cpp's
            // tolerance: mean <= 1 code, max <= 64).
            const Png golden = readImageBytes(testDataPath("thumbnails/" + preset.id + ".png"));
            QCOMPARE(golden.px.size(), png.px.size());
            double mean = 0.0;
            int maxAbs = 0;
            for (size_t i = 0; i < png.px.size(); ++i) {
                const int e = std::abs(int(png.px[i]) - int(golden.px[i]));
                mean += e;
                maxAbs = std::max(maxAbs, e);
            }
            mean /= double(png.px.size());
            QVERIFY2(mean <= 1.0 && maxAbs <= 64, qPrintable(q(preset.id) + QString(": mean %1 max %2").arg(mean).arg(maxAbs)));
        }
        QVERIFY(r.out.contains(QString("Rendered %1 thumbnails (64x64").arg(presets.size())));
    }

    void presetsFolderRendersLooseFilesAndFolders()
    {
        TempDir dir;
        writeTextFile(dir.file("in/red.json"), R"({"schemaVersion": 1, "name": "Red", "baseColor": [0.8, 0.02, 0.02], "roughness": 0.6})");
        writeTextFile(dir.file("in/blue/blue.json"), R"({"schemaVersion": 1, "name": "Blue", "baseColor": [0.02, 0.02, 0.8]})");
        writeTextFile(dir.file("in/notes.txt"), "not a preset");
        const std::string out = dir.file("out");
        const auto r = runLookbench({"thumbnails", q(out), "--size", "40", "--presets", q(dir.file("in"))});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QCOMPARE(filesIn(out), 2);
        const Png red = readImageBytes(out + "/red.png");
        const Png blue = readImageBytes(out + "/blue.png");
        QCOMPARE(red.width, 40);
        QCOMPARE(blue.height, 40);
        // The sphere's centre shows the base colour lit by the studio HDRI; the corner is the rig's grey.
        QVERIFY(red.at(20, 22, 0) > red.at(20, 22, 2) + 60);
        QVERIFY(blue.at(20, 22, 2) > blue.at(20, 22, 0) + 60);
        QCOMPARE(red.at(0, 0, 0), red.at(0, 0, 2));
        QCOMPARE(red.at(0, 0, 0), blue.at(0, 0, 0));
    }

    void badInputsExitOneNamingTheFileAndWriteNothing_data()
    {
        QTest::addColumn<QString>("json");
        QTest::addColumn<QString>("expected");
        QTest::addRow("syntax error") << R"({"schemaVersion": 1, "name": )" << "zz_bad.json";
        QTest::addRow("wrong type") << R"({"schemaVersion": 1, "roughness": "high"})" << "roughness";
        QTest::addRow("missing texture") << R"({"schemaVersion": 1, "textures": {"normal": {"path": "gone.png"}}})"
                                         << "gone.png";
    }

    void badInputsExitOneNamingTheFileAndWriteNothing()
    {
        QFETCH(QString, json);
        QFETCH(QString, expected);
        TempDir dir;
        writeTextFile(dir.file("in/good.json"), R"({"schemaVersion": 1, "name": "Good"})");
        writeTextFile(dir.file("in/zz_bad.json"), json.toStdString());
        const std::string out = dir.file("out");
        // An old thumbnail must survive the failed run byte for byte.
        writeTextFile(out + "/good.png", "old thumbnail");
        const auto r = runLookbench({"thumbnails", q(out), "--presets", q(dir.file("in"))});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("zz_bad.json"), qPrintable(r.err));
        QVERIFY2(r.err.contains(expected), qPrintable(r.err));
        QCOMPARE(readFileBytes(out + "/good.png"), std::string("old thumbnail"));
        QCOMPARE(filesIn(out), 1);
    }

    void badOptionsExitOne()
    {
        TempDir dir;
        auto r = runLookbench({"thumbnails"});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("DIR"), qPrintable(r.err));

        r = runLookbench({"thumbnails", q(dir.file("o")), "--size", "4"});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("--size"), qPrintable(r.err));

        r = runLookbench({"thumbnails", q(dir.file("o")), "--presets", q(dir.file("nowhere"))});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("nowhere") && r.err.contains("not a folder"), qPrintable(r.err));

        fs::create_directories(dir.file("empty"));
        r = runLookbench({"thumbnails", q(dir.file("o")), "--presets", q(dir.file("empty"))});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("empty") && r.err.contains("no presets"), qPrintable(r.err));

        // The output folder's place is taken by a file.
        writeTextFile(dir.file("file"), "x");
        writeTextFile(dir.file("in/good.json"), R"({"schemaVersion": 1})");
        r = runLookbench({"thumbnails", q(dir.file("file")), "--presets", q(dir.file("in"))});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("file: cannot create the folder"), qPrintable(r.err));
        QVERIFY(!fs::exists(dir.file("o")));
    }
};

QTEST_GUILESS_MAIN(ThumbnailsCliTest)
#include "test_thumbnails_cli.moc"
