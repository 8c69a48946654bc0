// `lookbench render --look`: a saved look decides exposure, tonemapper, camera and material; options
// given beside it override it; a look naming a missing file, or a broken look, exits 1 naming the file.
// The looks are written by hand, as a user or a script would, with only the keys they change.
#include "support/test_support.h"

#include <QFile>
#include <QTest>

#include <nlohmann/json.hpp>

#include <cmath>

using namespace lookbench::test;
using nlohmann::json;

namespace {
using Image = ImageFile<float>;

// A look file in `dir` with `patch` merged over the header (only the keys a test changes).
QString writeLook(const TempDir& dir, const std::string& name, const json& patch)
{
    json look = {{"schemaVersion", 1}, {"kind", "lookbench-look"}};
    for (const auto& [key, value] : patch.items())
        look[key] = value;
    writeTextFile(dir.file(name), look.dump(2));
    return QString::fromStdString(dir.file(name));
}

// Renders `look` small and fast (one sample, no point light, so only the look's settings differ).
Image render(const TempDir& dir, const QString& look, const std::string& out, const QStringList& extra = {})
{
    const QString path = QString::fromStdString(dir.file(out));
    const auto r = runLookbench(QStringList{"render", "--look", look, "--size", "48x36", "--out", path} + extra);
    if (r.exitCode != 0)
        qWarning("lookbench render failed: %s", qPrintable(r.err));
    return r.exitCode == 0 ? readImageFloat(path.toStdString()) : Image{};
}

double meanAbsDifference(const Image& a, const Image& b)
{
    double sum = 0.0;
    for (size_t i = 0; i < a.px.size(); ++i)
        sum += std::abs(double(a.px[i]) - double(b.px[i]));
    return a.px.empty() ? 0.0 : sum / double(a.px.size());
}

const json kSmall = {{"options", {{"msaaSamples", 1}}}, {"light", {{"enabled", false}}}};

json small(json patch)
{
    for (const auto& [key, value] : kSmall.items())
        if (!patch.contains(key))
            patch[key] = value;
    return patch;
}
} // namespace

class RenderLookCliTest : public QObject {
    Q_OBJECT
private slots:
    void initTestCase()
    {
        qunsetenv("DISPLAY");
        qunsetenv("WAYLAND_DISPLAY");
    }

    void exposureFromTheLookScalesTheExr()
    {
        TempDir dir;
        const Image a = render(dir, writeLook(dir, "ev0.lookbench", small({{"display", {{"exposureEV", 0}}}})), "a.exr");
        const Image b = render(dir, writeLook(dir, "ev1.lookbench", small({{"display", {{"exposureEV", 1}}}})), "b.exr");
        QCOMPARE(a.width, 48);
        QCOMPARE(b.px.size(), a.px.size());
        // EXR = scene-linear * 2^EV in half floats: doubling is exact in half, so equal to its precision.
        double brightest = 0.0;
        for (size_t i = 0; i < a.px.size(); ++i) {
            QVERIFY2(std::abs(b.px[i] - 2.0f * a.px[i]) <= 1e-3f * std::max(1e-3f, b.px[i]),
                     qPrintable(QString("%1: %2 vs 2 * %3").arg(i).arg(b.px[i]).arg(a.px[i])));
            brightest = std::max(brightest, double(a.px[i]));
        }
        QVERIFY(brightest > 0.05); // not a black frame
    }

    void tonemapperChangesThePngNotTheExr()
    {
        TempDir dir;
        const QString linear = writeLook(dir, "linear.lookbench", small({{"display", {{"tonemapper", "linear"}}}}));
        const QString agx = writeLook(dir, "agx.lookbench", small({{"display", {{"tonemapper", "agx"}}}}));
        const Image pngLinear = render(dir, linear, "linear.png"), pngAgx = render(dir, agx, "agx.png");
        const Image exrLinear = render(dir, linear, "linear.exr"), exrAgx = render(dir, agx, "agx.exr");
        QCOMPARE(pngLinear.width, 48);
        QCOMPARE(pngAgx.px.size(), pngLinear.px.size());
        QVERIFY2(meanAbsDifference(pngLinear, pngAgx) > 0.02,
                 qPrintable(QString::number(meanAbsDifference(pngLinear, pngAgx))));
        QCOMPARE(exrLinear.width, 48);
        QVERIFY(exrAgx.px == exrLinear.px); // the tonemapper is display only
    }

    void cameraFromTheLookIsUsedAsIs()
    {
        TempDir dir;
        const Image front = render(dir, writeLook(dir, "front.lookbench", small({{"camera", {{"yawDegrees", 0}}}})),
                                   "front.png");
        const Image side = render(dir, writeLook(dir, "side.lookbench", small({{"camera", {{"yawDegrees", 90}}}})),
                                  "side.png");
        QCOMPARE(front.width, 48);
        QCOMPARE(side.px.size(), front.px.size());
        QVERIFY2(meanAbsDifference(front, side) > 0.01, qPrintable(QString::number(meanAbsDifference(front, side))));
    }

    void lookCameraIsNotReframed()
    {
        TempDir dir;
        // `--geometry plane` frames the plane (target on it, 35 degrees above, distance 3); a look showing
        // the plane keeps its own camera, and with that framing written into it gives the same image.
        const QString plain = QString::fromStdString(dir.file("plain.exr"));
        const auto r = runLookbench({"render", "--geometry", "plane", "--size", "48x36", "--out", plain});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        const Image framed = readImageFloat(plain.toStdString());
        const json plane = {{"showSphere", false}, {"showPlane", true}};
        const Image kept = render(dir, writeLook(dir, "kept.lookbench", {{"objects", plane}}), "kept.exr");
        const Image same = render(dir, writeLook(dir, "same.lookbench",
                                                 {{"objects", plane},
                                                  {"camera", {{"target", {0, -1, 0}}, {"pitchDegrees", 35}, {"distance", 3}}}}),
                                  "same.exr");
        QCOMPARE(framed.width, 48);
        QCOMPARE(kept.px.size(), framed.px.size());
        QVERIFY2(meanAbsDifference(kept, framed) > 0.01, qPrintable(QString::number(meanAbsDifference(kept, framed))));
        QVERIFY2(same.px == framed.px, qPrintable(QString::number(meanAbsDifference(same, framed))));
    }

    void materialOptionOverridesTheLooksMaterial()
    {
        TempDir dir;
        writeTextFile(dir.file("red.json"), R"({"schemaVersion": 1, "baseColor": [1, 0, 0], "metallic": 0})");
        writeTextFile(dir.file("materials/blue.json"), R"({"schemaVersion": 1, "baseColor": [0, 0, 1], "metallic": 0})");
        // The look names its material relative to its own folder.
        const QString look = writeLook(dir, "red.lookbench",
                                       small({{"material", "red.json"}, {"display", {{"tonemapper", "linear"}}}}));
        const Image red = render(dir, look, "red.png");
        QCOMPARE(red.width, 48);
        QVERIFY2(red.at(24, 18, 0) > 2.0f * red.at(24, 18, 2), qPrintable(QString("%1 %2").arg(red.at(24, 18, 0))
                                                                           .arg(red.at(24, 18, 2))));
        const Image blue = render(dir, look, "blue.png", {"--material", QString::fromStdString(dir.file("materials/blue.json"))});
        QCOMPARE(blue.width, 48);
        QVERIFY2(blue.at(24, 18, 2) > 2.0f * blue.at(24, 18, 0), qPrintable(QString("%1 %2").arg(blue.at(24, 18, 0))
                                                                             .arg(blue.at(24, 18, 2))));
        // Other options override too: --size and --exposure.
        const QString out = QString::fromStdString(dir.file("big.exr"));
        const auto r = runLookbench({"render", "--look", look, "--size", "20x10", "--exposure", "2", "--out", out});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QCOMPARE(readImageFloat(out.toStdString()).width, 20);
    }

    void lookNamingMissingFilesExitsOneNamingThem()
    {
        TempDir dir;
        const QString out = QString::fromStdString(dir.file("never.png"));
        auto r = runLookbench({"render", "--look", writeLook(dir, "h.lookbench", {{"environment", {{"hdriPath", "gone/sky.exr"}}}}),
                               "--out", out});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains(QString::fromStdString(dir.file("gone/sky.exr"))), qPrintable(r.err));
        QVERIFY2(r.err.contains("h.lookbench: environment.hdriPath: "), qPrintable(r.err));

        r = runLookbench({"render", "--look", writeLook(dir, "m.lookbench", {{"material", "nope.json"}}), "--out", out});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains(QString::fromStdString(dir.file("nope.json"))), qPrintable(r.err));

        r = runLookbench({"render", "--look", writeLook(dir, "g.lookbench", {{"objects", {{"modelPath", "teapot.glb"}}}}),
                          "--out", out});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains(QString::fromStdString(dir.file("teapot.glb"))), qPrintable(r.err));

        r = runLookbench({"render", "--look", writeLook(dir, "o.lookbench", {{"display", {{"ocioConfig", "cfg.ocio"}}}}),
                          "--out", out});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains(QString::fromStdString(dir.file("cfg.ocio"))), qPrintable(r.err));
        QVERIFY(!QFile::exists(out));
    }

    void brokenLookExitsOneNamingIt()
    {
        TempDir dir;
        const QString out = QString::fromStdString(dir.file("never.png"));
        writeTextFile(dir.file("broken.lookbench"), "{ \"schemaVersion\": 1, ");
        auto r = runLookbench({"render", "--look", QString::fromStdString(dir.file("broken.lookbench")), "--out", out});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains(QString::fromStdString(dir.file("broken.lookbench")) + ": line 1"), qPrintable(r.err));

        r = runLookbench({"render", "--look", writeLook(dir, "fov.lookbench", {{"camera", {{"fovYDegrees", 500}}}}),
                          "--out", out});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("fov.lookbench: camera.fovYDegrees: must be in [1, 179], got 500"), qPrintable(r.err));

        r = runLookbench({"render", "--look", QString::fromStdString(dir.file("none.lookbench")), "--out", out});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains(QString::fromStdString(dir.file("none.lookbench")) + ": file not found"),
                 qPrintable(r.err));
        QVERIFY(!QFile::exists(out));
    }
};

QTEST_GUILESS_MAIN(RenderLookCliTest)
#include "test_render_look_cli.moc"
