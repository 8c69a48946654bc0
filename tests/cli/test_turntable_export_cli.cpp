// `lookbench turntable` and the export options of `lookbench render` as a user runs them: frames
// named frame_0000.png ... of the right count and size that differ from one another; a transparent
// render's alpha (coverage: opaque at the sphere, clear at the corners); a supersampled render;
// a size past one tile drawn in tiles; bad values refused with the option named.
#include "support/test_support.h"

#include <QTest>

#include <filesystem>

using namespace lookbench::test;
namespace fs = std::filesystem;

namespace {
QString q(const std::string& s)
{
    return QString::fromStdString(s);
}

double meanAbsDifference(const ImageFile<std::uint8_t>& a, const ImageFile<std::uint8_t>& b)
{
    double sum = 0.0;
    for (size_t i = 0; i < a.px.size(); ++i)
        sum += std::abs(int(a.px[i]) - int(b.px[i]));
    return sum / double(a.px.size());
}
} // namespace

class TurntableExportCliTest : public QObject {
    Q_OBJECT
private slots:
    void initTestCase()
    {
        qunsetenv("DISPLAY");
        qunsetenv("WAYLAND_DISPLAY");
    }

    void turntableWritesNumberedFramesThatDiffer()
    {
        TempDir dir;
        const std::string out = dir.file("frames");
        const auto r = runLookbench(
            {"turntable", "--frames", "4", "--size", "48x36", "--samples", "1", "--out", q(out)});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        int count = 0;
        for ([[maybe_unused]] const auto& e : fs::directory_iterator(out))
            ++count;
        QCOMPARE(count, 4);
        std::vector<ImageFile<std::uint8_t>> frames;
        for (const char* name : {"frame_0000.png", "frame_0001.png", "frame_0002.png", "frame_0003.png"}) {
            frames.push_back(readImageBytes(out + "/" + name));
            QCOMPARE(frames.back().width, 48);
            QCOMPARE(frames.back().height, 36);
        }
        // The camera turns 90 degrees a frame: the sky behind the sphere moves, the frames differ.
        for (size_t i = 1; i < frames.size(); ++i) {
            const double d = meanAbsDifference(frames[i - 1], frames[i]);
            QVERIFY2(d > 1.0, qPrintable(QString("frames %1 and %2 differ by %3").arg(i - 1).arg(i).arg(d)));
        }
    }

    void turntableRefusesBadInput()
    {
        TempDir dir;
        auto r = runLookbench({"turntable", "--frames", "0", "--out", q(dir.file("f"))});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("--frames"), qPrintable(r.err));
        r = runLookbench({"turntable", "--size", "9000x10", "--out", q(dir.file("f"))});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("outside 1..8192"), qPrintable(r.err));
        QVERIFY(writeTextFile(dir.file("file"), "x"));
        r = runLookbench({"turntable", "--frames", "1", "--out", q(dir.file("file"))});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("not a folder"), qPrintable(r.err));
        r = runLookbench({"turntable"});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("--out"), qPrintable(r.err));
    }

    void transparentRenderHasCoverageAlpha()
    {
        TempDir dir;
        const std::string out = dir.file("t.png");
        const auto r = runLookbench({"render", "--size", "64x48", "--samples", "4", "--transparent", "--out", q(out)});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        const auto img = readImageBytes(out);
        QCOMPARE(img.channels, 4);
        QCOMPARE(int(img.at(32, 24, 3)), 255); // the sphere
        QCOMPARE(int(img.at(1, 1, 3)), 0);     // the sky is gone
        QCOMPARE(int(img.at(1, 1, 0)), 0);
        int partial = 0;
        for (int y = 0; y < 48; ++y)
            for (int x = 0; x < 64; ++x)
                partial += img.at(x, y, 3) > 0 && img.at(x, y, 3) < 255;
        QVERIFY(partial > 10); // MSAA edges: partial coverage
    }

    void supersampledAndTiledRendersHaveTheirSize()
    {
        TempDir dir;
        const std::string ss = dir.file("ss.png");
        auto r = runLookbench({"render", "--size", "40x30", "--supersample", "3", "--samples", "1", "--out", q(ss)});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QVERIFY2(r.out.contains("3x3 supersampled"), qPrintable(r.out));
        QCOMPARE(readImageBytes(ss).width, 40);
        // Wider than one tile (1024 render pixels): drawn in tiles, progress on stderr.
        const std::string wide = dir.file("wide.png");
        r = runLookbench({"render", "--size", "2100x16", "--samples", "1", "--out", q(wide)});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QVERIFY2(r.err.contains("tile 3 of 3"), qPrintable(r.err));
        const auto img = readImageBytes(wide);
        QCOMPARE(img.width, 2100);
        QCOMPARE(img.height, 16);
    }

    void exportOptionsAreChecked()
    {
        TempDir dir;
        auto r = runLookbench({"render", "--supersample", "5", "--out", q(dir.file("x.png"))});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("--supersample"), qPrintable(r.err));
        r = runLookbench({"render", "--transparent", "--out", q(dir.file("x.exr"))});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("apply to .png output only"), qPrintable(r.err));
        r = runLookbench({"render", "--size", "8200x8", "--out", q(dir.file("x.png"))});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("at most 8192x8192"), qPrintable(r.err));
        QVERIFY(!fs::exists(dir.file("x.png")));
    }
};

QTEST_MAIN(TurntableExportCliTest)
#include "test_turntable_export_cli.moc"
