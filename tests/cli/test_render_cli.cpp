// `lookbench render` as a user runs it: headless, real files in, images out; bad inputs exit 1 with
// a message naming the file, and a failed run leaves an existing output untouched.
#include "support/test_support.h"

#include <QTest>

#include <filesystem>
#include <vector>

using namespace lookbench::test;

namespace {
using Image = ImageFile<float>;

int filesIn(const std::string& dir)
{
    int n = 0;
    for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir))
        ++n;
    return n;
}
} // namespace

class RenderCliTest : public QObject {
    Q_OBJECT
private slots:
    void initTestCase()
    {
        qunsetenv("DISPLAY");
        qunsetenv("WAYLAND_DISPLAY");
    }

    void sphereToExrIsSceneLinear()
    {
        TempDir dir;
        const auto r = runLookbench({"render", "--size", "64x48", "--no-light", "--out", QString::fromStdString(dir.file("s.exr"))});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        const Image img = readImageFloat(dir.file("s.exr"));
        QCOMPARE(img.width, 64);
        QCOMPARE(img.height, 48);
        QVERIFY(img.channels >= 3);
        for (float v : img.px)
            QVERIFY(std::isfinite(v) && v >= 0.0f);
        // The grey sphere lit by the studio HDRI is brighter than nothing, and differs from the sky.
        QVERIFY(img.at(32, 24, 1) > 0.05f);
        QVERIFY(std::abs(img.at(32, 24, 1) - img.at(1, 1, 1)) > 0.01f);
        QCOMPARE(filesIn(dir.path()), 1); // no temporary file left behind
    }

    void exposureDoublesTheExr()
    {
        TempDir dir;
        const QString a = QString::fromStdString(dir.file("a.exr")), b = QString::fromStdString(dir.file("b.exr"));
        QCOMPARE(runLookbench({"render", "--size", "32x24", "--out", a}).exitCode, 0);
        QCOMPARE(runLookbench({"render", "--size", "32x24", "--exposure", "1", "--out", b}).exitCode, 0);
        const Image ia = readImageFloat(a.toStdString()), ib = readImageFloat(b.toStdString());
        QCOMPARE(ia.px.size(), ib.px.size());
        // 2^1 exactly in float, then stored as float EXR: equal to rounding.
        for (size_t i = 0; i < ia.px.size(); ++i)
            QVERIFY(std::abs(ib.px[i] - 2.0f * ia.px[i]) <= 1e-5f * std::max(1.0f, ib.px[i]));
    }

    void gltfModelToPng()
    {
        TempDir dir;
        const QString out = QString::fromStdString(dir.file("quad.png"));
        const auto r = runLookbench({"render", "--geometry", QString::fromStdString(testDataPath("scene_red_quad.gltf")),
                                     "--size", "80x60", "--tonemapper", "linear", "--out", out});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        const Image img = readImageFloat(out.toStdString());
        QCOMPARE(img.width, 80);
        QCOMPARE(img.height, 60);
        // The model's own material (red dielectric) fills the framed centre.
        const float red = img.at(40, 30, 0), green = img.at(40, 30, 1);
        QVERIFY2(red > 0.3f && red > 3.0f * green, qPrintable(QString("%1 %2").arg(red).arg(green)));
    }

    void badInputsExitOneNamingTheFile()
    {
        TempDir dir;
        const QString out = QString::fromStdString(dir.file("keep.png"));
        QVERIFY(writeTextFile(out.toStdString(), "previous"));
        const QString missing = QString::fromStdString(dir.file("no-such.exr"));
        auto r = runLookbench({"render", "--hdri", missing, "--out", out});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains(missing), qPrintable(r.err));

        const QString badMaterial = QString::fromStdString(dir.file("bad.json"));
        QVERIFY(writeTextFile(badMaterial.toStdString(), "{ not json"));
        r = runLookbench({"render", "--material", badMaterial, "--out", out});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("bad.json"), qPrintable(r.err));

        const QString badModel = QString::fromStdString(dir.file("broken.gltf"));
        QVERIFY(writeTextFile(badModel.toStdString(), "{\"asset\": 12}"));
        r = runLookbench({"render", "--geometry", badModel, "--out", out});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("broken.gltf"), qPrintable(r.err));

        r = runLookbench({"render", "--size", "12by5", "--out", out});
        QCOMPARE(r.exitCode, 1);
        QVERIFY(r.err.contains("--size"));
        r = runLookbench({"render", "--tonemapper", "sepia", "--out", out});
        QCOMPARE(r.exitCode, 1);
        QVERIFY(r.err.contains("sepia"));
        r = runLookbench({"render", "--out", QString::fromStdString(dir.file("x.bmp"))});
        QCOMPARE(r.exitCode, 1);
        QVERIFY(r.err.contains("x.bmp"));

        // None of the failures touched the existing output.
        QCOMPARE(readFileBytes(out.toStdString()), std::string("previous"));
    }
};

QTEST_GUILESS_MAIN(RenderCliTest)
#include "test_render_cli.moc"
