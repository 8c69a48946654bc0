// Hostile inputs through the command line, as a user or a script meets them: mistyped commands, no
// display, limits the GPU cannot meet, names at the file system's limits, bakes into used folders or
// cut short by a signal, images whose values a 16-bit target or a lat-long loader would change.
// Messages are asserted whole (docs/hostile-inputs.md).
#include "support/test_support.h"

#include <OpenImageIO/imageio.h>
#include <QProcess>
#include <nlohmann/json.hpp>
#include <QTest>
#include <QThread>

#include <filesystem>

using lookbench::test::runLookbench;
using lookbench::test::TempDir;
namespace fs = std::filesystem;

namespace {

QString q(const std::string& s)
{
    return QString::fromStdString(s);
}

void writeExr(const std::string& path, int w, int h, const std::vector<float>& rgb)
{
    QVERIFY(lookbench::test::writeImageFile(path, w, h, 3, OIIO::TypeDesc::FLOAT, rgb));
}

std::vector<std::string> namesIn(const std::string& folder)
{
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(folder))
        names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

const QString kCommandList =
    "Commands: bake, report, gl-info, render, tonemap, export, import, thumbnails, turntable, bench. See 'lookbench --help'.\n";

} // namespace

class HostileCliTest : public QObject {
    Q_OBJECT
private slots:
    void unknownCommandsAndOptionsListTheCommands()
    {
        auto r = runLookbench({"rendr", "--out", "x.png"});
        QCOMPARE(r.exitCode, 2);
        QCOMPARE(r.err, "lookbench: unknown command 'rendr' (did you mean 'render'?)\n" + kCommandList);
        r = runLookbench({"--bogus"});
        QCOMPARE(r.exitCode, 2);
        QCOMPARE(r.err, "lookbench: unknown option '--bogus'\n" + kCommandList);
    }
    void theEditorWithoutADisplaySaysSo()
    {
        const QByteArray display = qgetenv("DISPLAY"), platform = qgetenv("QT_QPA_PLATFORM");
        qunsetenv("DISPLAY");
        qunsetenv("WAYLAND_DISPLAY");
        qunsetenv("QT_QPA_PLATFORM");
        const auto r = runLookbench({}, 30000);
        if (!display.isEmpty())
            qputenv("DISPLAY", display);
        if (!platform.isEmpty())
            qputenv("QT_QPA_PLATFORM", platform);
        QCOMPARE(r.exitCode, 1);
        QCOMPARE(r.err, QString("lookbench: cannot open the editor: no display (DISPLAY and WAYLAND_DISPLAY are not "
                                "set). The commands run headless; see 'lookbench --help'.\n"));
    }
    void badOutputsAndStrayArgumentsFailBeforeTheWork()
    {
        TempDir dir;
        fs::create_directories(dir.file("isdir.png"));
        auto r = runLookbench({"render", "--size", "8x8", "--out", q(dir.file("isdir.png"))});
        QCOMPARE(r.exitCode, 1);
        QCOMPARE(r.err, "lookbench render: " + q(dir.file("isdir.png")) + ": is a folder, not a file\n");
        r = runLookbench({"render", "--size", "8x8", "--out", q(dir.file("x.png")), "extra"});
        QCOMPARE(r.exitCode, 1);
        QCOMPARE(r.err, QString("lookbench render: unexpected argument 'extra' (see 'lookbench render --help')\n"));
        r = runLookbench({"bake", "--hdri", q(lookbench::test::resourcePath("hdri/studio.exr")), "--out", ""});
        QCOMPARE(r.exitCode, 1);
        QCOMPARE(r.err, QString("lookbench bake: --out: no folder name given\n"));
        QCOMPARE(namesIn(dir.path()), std::vector<std::string>{"isdir.png"});
    }
    void samplesAreWhatTheHelpSays()
    {
        TempDir dir;
        auto r = runLookbench({"render", "--samples", "3", "--out", q(dir.file("x.png"))});
        QCOMPARE(r.exitCode, 1);
        QCOMPARE(r.err, QString("lookbench render: --samples must be 1, 2, 4 or 8, got '3'\n"));
        r = runLookbench({"render", "--samples", "16", "--out", q(dir.file("x.png"))});
        QCOMPARE(r.exitCode, 1);
        QCOMPARE(r.err, QString("lookbench render: --samples must be an integer in [1, 8], got '16'\n"));
        QVERIFY(!fs::exists(dir.file("x.png")));
    }
    void aFrameTheGpuCannotHoldIsAClearError()
    {
        TempDir dir;
        const auto r = runLookbench({"render", "--size", "8192x8192", "--samples", "8", "--no-light", "--out",
                                     q(dir.file("x.png"))});
        // Either the GL's sample limit or its memory refuses it; both say what to change.
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("lookbench render: --samples 8: this GL allows at most") ||
                     r.err.contains("lookbench render: cannot allocate the multisampled frame of 8192x8192 at 8 "
                                    "samples (framebuffer status 0x8CD6): not enough GPU memory for it; use fewer "
                                    "samples or a smaller size"),
                 qPrintable(r.err));
        QVERIFY(!fs::exists(dir.file("x.png")));
    }
    void renderPrintsTheHdriNotesAndClampsTheHalfRangeExplicitly()
    {
        TempDir dir;
        const float nan = std::numeric_limits<float>::quiet_NaN();
        // Brighter than a half float holds: the target saturates (or overflows, on some GPUs), and one
        // stop of exposure takes it past 65504 in any case.
        std::vector<float> sky(16 * 8 * 3, 1e6f);
        sky[0] = nan;
        writeExr(dir.file("sky.exr"), 16, 8, sky);
        const auto r = runLookbench({"render", "--hdri", q(dir.file("sky.exr")), "--size", "16x16", "--samples", "1",
                                     "--no-light", "--exposure", "1", "--out", q(dir.file("Out.EXR"))});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QVERIFY2(r.err.contains("lookbench render: " + q(dir.file("sky.exr")) +
                                ": set 1 NaN, 0 Inf and 0 negative channel values to 0\n"),
                 qPrintable(r.err));
        QVERIFY2(r.err.contains("lookbench render: " + q(dir.file("Out.EXR")) +
                                ": clamped 768 channel values beyond the half-float range (65504) or NaN\n"),
                 qPrintable(r.err));
        auto in = OIIO::ImageInput::open(dir.file("Out.EXR"));
        QVERIFY(in);
        QCOMPARE(in->spec().format, OIIO::TypeDesc(OIIO::TypeDesc::HALF));
        std::vector<float> px(16 * 16 * 3);
        QVERIFY(in->read_image(0, 0, 0, 3, OIIO::TypeDesc::FLOAT, px.data()));
        for (float v : px)
            QCOMPARE(v, 65504.0f); // sky and sphere alike beyond the range: the explicit maximum
    }
    void dotNamesAndLongNamesAreValidOutputs()
    {
        TempDir dir;
        auto r = runLookbench({"render", "--size", "8x8", "--samples", "1", "--out", q(dir.file(".png"))});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QVERIFY(lookbench::test::readImageBytes(dir.file(".png")).width == 8);
        const std::string longName = dir.file(std::string(246, 'l') + ".png"); // 250 bytes
        r = runLookbench({"render", "--size", "8x8", "--samples", "1", "--out", q(longName)});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QCOMPARE(lookbench::test::readImageBytes(longName).width, 8);
        QCOMPARE(namesIn(dir.path()), (std::vector<std::string>{".png", std::string(246, 'l') + ".png"}));
    }
    void anOutputInAMissingFolderNamesItOnce()
    {
        TempDir dir;
        const std::string out = dir.file("no/such/x.png");
        const auto r = runLookbench({"render", "--size", "8x8", "--samples", "1", "--out", q(out)});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.endsWith("lookbench render: " + q(out) + ": the folder " + q(dir.file("no/such")) +
                                " does not exist\n"),
                 qPrintable(r.err));
        QCOMPARE(r.err.count(q(out)), 1);
        QVERIFY(!r.err.contains(".tmp-"));
    }
    void radianceNearTheFloatMaximumBakesToFiniteMaps()
    {
        TempDir dir;
        std::vector<float> sky(16 * 8 * 3, 1.0f);
        for (int i = 0; i < 12; ++i)
            sky[size_t(i)] = 3e38f; // four texels near the float maximum
        writeExr(dir.file("max.exr"), 16, 8, sky);
        const auto r = runLookbench({"bake", "--hdri", q(dir.file("max.exr")), "--out", q(dir.file("bake")),
                                     "--cube-size", "16", "--prefilter-size", "8"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QVERIFY2(r.err.contains(": clamped 12 channel values above 1e9 to 1e9 (the radiance limit)\n"), qPrintable(r.err));
        QVERIFY2(!r.out.contains("inf") && !r.out.contains("nan"), qPrintable(r.out));
        for (const std::string name : {"irradiance.exr", "prefilter_0.exr", "prefilter_1.exr"}) {
            const auto image = lookbench::test::readImageFloat(dir.file("bake/" + name));
            QVERIFY(image.width > 0);
            for (float v : image.px)
                QVERIFY2(std::isfinite(v), name.c_str());
        }
        // nlohmann writes a non-finite number as null: every value of the report must be a finite one.
        const auto report = nlohmann::json::parse(lookbench::test::readFileBytes(dir.file("bake/report.json")));
        std::vector<const nlohmann::json*> open{&report};
        while (!open.empty()) {
            const nlohmann::json* v = open.back();
            open.pop_back();
            QVERIFY(!v->is_null());
            if (v->is_number())
                QVERIFY(std::isfinite(v->get<double>()));
            for (const auto& child : *v)
                if (v->is_structured())
                    open.push_back(&child);
        }
        QCOMPARE(report["source"]["maxValue"].get<double>(), 1e9);
    }
    void unreadableTextureIsOneMessageWithItsReason()
    {
        TempDir dir;
        fs::create_directories(dir.file("normal.png"));
        lookbench::test::writeTextFile(dir.file("m.json"),
                                       "{\"schemaVersion\": 1, \"textures\": {\"normal\": {\"path\": \"normal.png\"}}}");
        const auto r = runLookbench({"render", "--material", q(dir.file("m.json")), "--size", "8x8", "--out",
                                     q(dir.file("x.png"))});
        QCOMPARE(r.exitCode, 1);
        QCOMPARE(r.err, "lookbench render: " + q(dir.file("m.json")) + ": textures.normal: " + q(dir.file("normal.png")) +
                            ": is a folder, not a file\n");
    }
    void tonemapKeepsEveryPixelOfAWideImage()
    {
        TempDir dir;
        const int w = 16400, h = 2; // wider than llvmpipe's 16384 texture limit: drawn in tiles
        std::vector<float> px(size_t(w) * h * 3);
        for (size_t i = 0; i < px.size(); ++i)
            px[i] = float(i % 997) / 997.0f;
        writeExr(dir.file("wide.exr"), w, h, px);
        const auto r = runLookbench({"tonemap", q(dir.file("wide.exr")), q(dir.file("wide-out.exr")), "--tonemapper",
                                     "linear"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QVERIFY2(!r.err.contains("aspect") && !r.err.contains("downsampled"), qPrintable(r.err));
        auto in = OIIO::ImageInput::open(dir.file("wide-out.exr"));
        QVERIFY(in);
        QCOMPARE(in->spec().width, w);
        QCOMPARE(in->spec().height, h);
        std::vector<float> out(px.size());
        QVERIFY(in->read_image(0, 0, 0, 3, OIIO::TypeDesc::FLOAT, out.data()));
        for (size_t i = 0; i < out.size(); i += 1231) // linear, exposure 0, no encoding: values unchanged
            QVERIFY2(std::abs(out[i] - std::min(px[i], 1.0f)) < 1e-6f, qPrintable(QString::number(i)));
    }
    void bakeReplacesAnEarlierDeeperBakeWhole()
    {
        TempDir dir;
        const std::string out = dir.file("bake");
        const QString hdri = q(lookbench::test::resourcePath("hdri/studio.exr"));
        auto r = runLookbench({"bake", "--hdri", hdri, "--out", q(out), "--cube-size", "64", "--prefilter-size", "64"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QVERIFY(fs::exists(out + "/prefilter_4.exr"));
        r = runLookbench({"bake", "--hdri", hdri, "--out", q(out), "--cube-size", "64", "--prefilter-size", "16"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QCOMPARE(namesIn(out), (std::vector<std::string>{"brdf_lut.exr", "irradiance.exr", "prefilter_0.exr",
                                                         "prefilter_1.exr", "prefilter_2.exr", "report.json"}));
        QCOMPARE(namesIn(dir.path()), std::vector<std::string>{"bake"}); // no staging folder left
    }
    void bakeRefusesAFolderOfOtherFilesUnlessForced()
    {
        TempDir dir;
        const std::string out = dir.file("mine");
        lookbench::test::writeTextFile(out + "/notes.txt", "keep me");
        lookbench::test::writeTextFile(out + "/prefilter_9.exr", "stale");
        const QString hdri = q(lookbench::test::resourcePath("hdri/studio.exr"));
        auto r = runLookbench({"bake", "--hdri", hdri, "--out", q(out), "--cube-size", "16", "--prefilter-size", "8"});
        QCOMPARE(r.exitCode, 1);
        QCOMPARE(r.err, "lookbench bake: " + q(out) + ": holds files a bake does not write (notes.txt); choose an "
                                                      "empty folder, or pass --force to write the bake beside them\n");
        r = runLookbench({"bake", "--hdri", hdri, "--out", q(out), "--cube-size", "16", "--prefilter-size", "8",
                          "--force"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QCOMPARE(namesIn(out), (std::vector<std::string>{"brdf_lut.exr", "irradiance.exr", "notes.txt",
                                                         "prefilter_0.exr", "prefilter_1.exr", "report.json"}));
        QCOMPARE(lookbench::test::readFileBytes(out + "/notes.txt"), std::string("keep me"));
        lookbench::test::writeTextFile(dir.file("file"), "x");
        r = runLookbench({"bake", "--hdri", hdri, "--out", q(dir.file("file"))});
        QCOMPARE(r.err, "lookbench bake: " + q(dir.file("file")) + ": is a file, not a folder\n");
    }
    void aBakeCutShortLeavesTheEarlierOneAndNoTemporaries()
    {
        TempDir dir;
        const std::string out = dir.file("bake");
        const QString hdri = q(lookbench::test::resourcePath("hdri/studio.exr"));
        auto r = runLookbench({"bake", "--hdri", hdri, "--out", q(out), "--cube-size", "16", "--prefilter-size", "8"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        const std::string before = lookbench::test::readFileBytes(out + "/report.json");
        // A large bake spends seconds writing its EXRs: signal it as soon as its staging folder appears.
        QProcess bake;
        bake.start(QStringLiteral(LOOKBENCH_BINARY), {"bake", "--hdri", hdri, "--out", q(out), "--cube-size", "1024",
                                                      "--prefilter-size", "1024", "--samples", "1"});
        QVERIFY(bake.waitForStarted());
        bool signalled = false;
        for (int i = 0; i < 60000 && bake.state() == QProcess::Running && !signalled; ++i) {
            for (const std::string& name : namesIn(dir.path()))
                if (name.rfind(".bake.tmp-", 0) == 0) {
                    bake.terminate(); // SIGTERM
                    signalled = true;
                }
            QThread::msleep(2);
        }
        QVERIFY(bake.waitForFinished(60000));
        QVERIFY2(signalled, "the bake finished before its staging folder was seen");
        QCOMPARE(bake.exitStatus(), QProcess::CrashExit); // ended by the signal
        QCOMPARE(namesIn(dir.path()), std::vector<std::string>{"bake"});
        QCOMPARE(lookbench::test::readFileBytes(out + "/report.json"), before);
    }
};

QTEST_GUILESS_MAIN(HostileCliTest)
#include "test_hostile_cli.moc"
