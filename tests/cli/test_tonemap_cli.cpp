// `lookbench tonemap` as a user runs it: EXR and PNG outputs against the CPU reference, OCIO views,
// and clear errors for bad input.
#include "core/display_settings.h"
#include "image/hdr_image.h"
#include "math/tonemap.h"
#include "support/test_support.h"

#include <OpenImageIO/imageio.h>

#include <QTest>

#include <cmath>

using namespace lookbench;
using lookbench::test::runLookbench;

namespace {
constexpr int kWidth = 32, kHeight = 6;

// Row y (from the top) is a log ramp 1e-3 .. 1e2 tinted per row, so a flipped output shows.
glm::vec3 inputPixel(int x, int y)
{
    const glm::vec3 tints[kHeight] = {{1, 1, 1}, {1, 0.5f, 0.1f}, {0.1f, 1, 0.3f}, {0.2f, 0.05f, 1}, {0.6f, 0.6f, 0.2f}, {1, 0, 0}};
    return std::pow(10.0f, -3.0f + 5.0f * float(x) / float(kWidth - 1)) * tints[y];
}

std::string writeInput(const test::TempDir& dir)
{
    std::vector<float> rgb;
    for (int y = 0; y < kHeight; ++y)
        for (int x = 0; x < kWidth; ++x) {
            const glm::vec3 p = inputPixel(x, y);
            rgb.insert(rgb.end(), {p.r, p.g, p.b});
        }
    const std::string path = dir.file("in.exr");
    const std::string error = writeExr(path, kWidth, kHeight, rgb.data());
    if (!error.empty())
        qFatal("%s", error.c_str());
    return path;
}

// The file's pixels as floats (8-bit files scaled to [0, 1] by OIIO), rows from the top.
std::vector<float> readPixels(const std::string& path, int* width, int* height)
{
    auto in = OIIO::ImageInput::open(path);
    if (!in)
        return {};
    const OIIO::ImageSpec& spec = in->spec();
    *width = spec.width;
    *height = spec.height;
    std::vector<float> all(size_t(spec.width) * size_t(spec.height) * size_t(spec.nchannels));
    in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, all.data());
    std::vector<float> rgb;
    for (size_t i = 0; i < size_t(spec.width) * size_t(spec.height); ++i)
        for (int c = 0; c < 3; ++c)
            rgb.push_back(all[i * size_t(spec.nchannels) + size_t(std::min(c, spec.nchannels - 1))]);
    return rgb;
}

float maxError(const std::vector<float>& got, const std::function<glm::vec3(int, int)>& expected)
{
    float worst = 0.0f;
    for (int y = 0; y < kHeight; ++y)
        for (int x = 0; x < kWidth; ++x) {
            const glm::vec3 e = expected(x, y);
            for (int c = 0; c < 3; ++c)
                worst = std::max(worst, std::abs(got[(size_t(y) * kWidth + size_t(x)) * 3 + size_t(c)] - e[c]));
        }
    return worst;
}
} // namespace

class TonemapCliTest : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { qunsetenv("OCIO"); }

    void exrHoldsTonemappedLinearValues()
    {
        test::TempDir dir;
        const std::string in = writeInput(dir);
        const auto r = runLookbench({"tonemap", "--tonemapper", "aces-hill", "--exposure", "1.5",
                                     QString::fromStdString(in), QString::fromStdString(dir.file("out.exr"))});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QVERIFY2(r.out.contains("aces-hill") && r.out.contains("ms"), qPrintable(r.out));
        int w = 0, h = 0;
        const auto got = readPixels(dir.file("out.exr"), &w, &h);
        QCOMPARE(w, kWidth);
        QCOMPARE(h, kHeight);
        DisplaySettings s;
        s.tonemapper = Tonemapper::AcesHill;
        s.exposureEV = 1.5f;
        s.encode = false;
        // The GPU pass is within 1e-6 of the reference (tests/renderer); 1e-3 is the bound.
        const float e = maxError(got, [&](int x, int y) { return tonemap::displayPixel(inputPixel(x, y), s); });
        QVERIFY2(e <= 1e-3f, qPrintable(QString::number(e)));
    }

    void pngHoldsEncodedImage()
    {
        test::TempDir dir;
        const std::string in = writeInput(dir);
        const auto r = runLookbench({"tonemap", "--tonemapper", "agx", QString::fromStdString(in),
                                     QString::fromStdString(dir.file("out.png"))});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        int w = 0, h = 0;
        const auto got = readPixels(dir.file("out.png"), &w, &h);
        QCOMPARE(w, kWidth);
        DisplaySettings s;
        s.tonemapper = Tonemapper::AgX;
        // Half a code value of rounding plus the GPU's 1e-6.
        const float e = maxError(got, [&](int x, int y) { return tonemap::displayPixel(inputPixel(x, y), s); });
        QVERIFY2(e <= 0.5f / 255.0f + 1e-4f, qPrintable(QString::number(e * 255.0f) + " code values"));
    }

    void gammaAndFalseColour()
    {
        test::TempDir dir;
        const std::string in = writeInput(dir);
        auto r = runLookbench({"tonemap", "--tonemapper", "reinhard", "--gamma", "2.0", QString::fromStdString(in),
                               QString::fromStdString(dir.file("gamma.png"))});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        int w = 0, h = 0;
        DisplaySettings s;
        s.tonemapper = Tonemapper::Reinhard;
        s.encoding = DisplayEncoding::Gamma;
        s.gamma = 2.0f;
        float e = maxError(readPixels(dir.file("gamma.png"), &w, &h),
                           [&](int x, int y) { return tonemap::displayPixel(inputPixel(x, y), s); });
        QVERIFY2(e <= 0.5f / 255.0f + 1e-4f, qPrintable(QString::number(e * 255.0f)));
        r = runLookbench({"tonemap", "--mode", "false-colour", QString::fromStdString(in),
                          QString::fromStdString(dir.file("fc.png"))});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        DisplaySettings f;
        f.view = DisplayView::FalseColour;
        e = maxError(readPixels(dir.file("fc.png"), &w, &h),
                     [&](int x, int y) { return tonemap::displayPixel(inputPixel(x, y), f); });
        QVERIFY2(e <= 0.5f / 255.0f + 1e-4f, qPrintable(QString::number(e * 255.0f)));
    }

    void ocioDisplayView()
    {
        test::TempDir dir;
        const std::string in = writeInput(dir);
        const auto r = runLookbench({"tonemap", "--ocio", QString::fromStdString(test::resourcePath("ocio/config.ocio")),
                                     "--display", "sRGB", "--view", "Standard", "--exposure", "-1",
                                     QString::fromStdString(in), QString::fromStdString(dir.file("ocio.png"))});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QVERIFY2(r.out.contains("OCIO sRGB / Standard"), qPrintable(r.out));
        int w = 0, h = 0;
        // The shipped sRGB / Standard view is the IEC curve on clipped scene values.
        const float e = maxError(readPixels(dir.file("ocio.png"), &w, &h), [&](int x, int y) {
            const glm::vec3 v = inputPixel(x, y) * 0.5f;
            return glm::vec3(tonemap::encodeSrgb(v.r), tonemap::encodeSrgb(v.g), tonemap::encodeSrgb(v.b));
        });
        QVERIFY2(e <= 0.5f / 255.0f + 1e-3f, qPrintable(QString::number(e * 255.0f)));
    }

    void errorsNameTheProblem()
    {
        test::TempDir dir;
        const std::string in = writeInput(dir);
        const QString inArg = QString::fromStdString(in);
        const QString out = QString::fromStdString(dir.file("out.png"));
        auto r = runLookbench({"tonemap", "--tonemapper", "filmic", inArg, out});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("filmic") && r.err.contains("pbr-neutral"), qPrintable(r.err));
        r = runLookbench({"tonemap", QString::fromStdString(dir.file("missing.exr")), out});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("missing.exr"), qPrintable(r.err));
        r = runLookbench({"tonemap", "--display", "sRGB", "--view", "Filmic", inArg, out});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("Filmic") && r.err.contains("Standard"), qPrintable(r.err));
        test::writeTextFile(dir.file("broken.ocio"), "ocio_profile_version: 2\ncolorspaces: [oops\n");
        r = runLookbench({"tonemap", "--ocio", QString::fromStdString(dir.file("broken.ocio")), inArg, out});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("broken.ocio"), qPrintable(r.err));
        r = runLookbench({"tonemap", inArg, QString::fromStdString(dir.file("out.jpg"))});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("out.jpg") && r.err.contains(".png"), qPrintable(r.err));
        r = runLookbench({"tonemap", "--gamma", "3", inArg, out});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("gamma"), qPrintable(r.err));
        r = runLookbench({"tonemap", inArg});
        QCOMPARE(r.exitCode, 1);
        QVERIFY(!QFile::exists(out));
        r = runLookbench({"tonemap", "--help"});
        QCOMPARE(r.exitCode, 0);
        QVERIFY(r.out.contains("--tonemapper") && r.out.contains("aces-narkowicz-0.6"));
    }
};

QTEST_GUILESS_MAIN(TonemapCliTest)
#include "test_tonemap_cli.moc"
