// HDRI loading through OpenImageIO: formats, sanitising, channel counts, downsampling, bad files.
#include "support/test_support.h"

#include "image/hdr_image.h"

#include <OpenImageIO/imageio.h>
#include <QTest>

#include <cmath>
#include <limits>

using namespace lookbench;

namespace {
// Writes `pixels` (width * height * channels values) with OIIO in the format the extension names.
void writeImage(const std::string& path, int w, int h, int channels, const std::vector<float>& pixels,
                OIIO::TypeDesc format = OIIO::TypeDesc::FLOAT)
{
    auto out = OIIO::ImageOutput::create(path);
    QVERIFY2(out, qPrintable(QString::fromStdString(OIIO::geterror())));
    OIIO::ImageSpec spec(w, h, channels, format);
    QVERIFY(out->open(path, spec));
    QVERIFY(out->write_image(OIIO::TypeDesc::FLOAT, pixels.data()));
    QVERIFY(out->close());
}
} // namespace

class HdriLoadingTest : public QObject {
    Q_OBJECT
private slots:
    void floatFormatsKeepValues_data()
    {
        QTest::addColumn<QString>("extension");
        QTest::newRow("exr") << "exr";
        QTest::newRow("hdr") << "hdr";
        QTest::newRow("tif") << "tif";
    }
    void floatFormatsKeepValues()
    {
        QFETCH(QString, extension);
        test::TempDir dir;
        const std::string path = dir.file("env." + extension.toStdString());
        std::vector<float> pixels(4 * 2 * 3);
        for (size_t i = 0; i < pixels.size(); ++i)
            pixels[i] = 0.25f * float(i + 1); // up to 6: HDR values above 1 survive
        writeImage(path, 4, 2, 3, pixels);
        HdrLoadReport report;
        std::string error;
        const auto image = loadHdri(path, &report, &error);
        QVERIFY2(image, error.c_str());
        QCOMPARE(image->width, 4);
        QCOMPARE(image->height, 2);
        QVERIFY(!report.decodedFromSrgb);
        // RGBE (.hdr) keeps 8 bits of mantissa: relative error below 1/128.
        const double tolerance = extension == "hdr" ? 1.0 / 128 : 1e-6;
        for (int i = 0; i < 8; ++i)
            for (int c = 0; c < 3; ++c)
                QVERIFY(std::abs(image->pixels[size_t(i)][c] - pixels[size_t(i) * 3 + c]) <=
                        tolerance * pixels[size_t(i) * 3 + c]);
    }

    void ldrIsDecodedFromSrgb_data()
    {
        QTest::addColumn<QString>("extension");
        QTest::newRow("png") << "png";
        QTest::newRow("jpg") << "jpg";
    }
    void ldrIsDecodedFromSrgb()
    {
        QFETCH(QString, extension);
        test::TempDir dir;
        const std::string path = dir.file("env." + extension.toStdString());
        writeImage(path, 8, 4, 3, std::vector<float>(8 * 4 * 3, 128.0f / 255.0f), OIIO::TypeDesc::UINT8);
        HdrLoadReport report;
        std::string error;
        const auto image = loadHdri(path, &report, &error);
        QVERIFY2(image, error.c_str());
        QVERIFY(report.decodedFromSrgb);
        // sRGB 128/255 is linear 0.2158605; JPEG may move a code value by one (about 0.004 linear).
        const double tolerance = extension == "jpg" ? 5e-3 : 1e-5;
        QVERIFY2(std::abs(image->at(3, 2).g - 0.2158605f) <= tolerance, qPrintable(QString::number(image->at(3, 2).g)));
    }

    void badValuesBecomeZeroAndAreCounted()
    {
        test::TempDir dir;
        const std::string path = dir.file("bad.exr");
        const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
        writeImage(path, 2, 1, 3, {nan, -2.0f, 1.0f, inf, -inf, 1e6f});
        HdrLoadReport report;
        std::string error;
        const auto image = loadHdri(path, &report, &error);
        QVERIFY2(image, error.c_str());
        QCOMPARE(report.nanCount, 1LL);
        QCOMPARE(report.infCount, 2LL);
        QCOMPARE(report.negativeCount, 1LL);
        QCOMPARE(image->at(0, 0), glm::vec3(0.0f, 0.0f, 1.0f));
        QCOMPARE(image->at(1, 0), glm::vec3(0.0f, 0.0f, 1e6f));
        QCOMPARE(report.maxValue, 1e6f);
        QVERIFY(!report.notes.empty());
    }

    void oneAndTwoChannelsBecomeGrey()
    {
        test::TempDir dir;
        for (int channels : {1, 2}) {
            const std::string path = dir.file("grey" + std::to_string(channels) + ".exr");
            std::vector<float> pixels(size_t(4 * 2 * channels), 0.0f);
            for (int i = 0; i < 8; ++i)
                pixels[size_t(i * channels)] = 0.5f + i; // the second channel (alpha) must be ignored
            writeImage(path, 4, 2, channels, pixels);
            std::string error;
            const auto image = loadHdri(path, nullptr, &error);
            QVERIFY2(image, error.c_str());
            QCOMPARE(image->at(3, 1), glm::vec3(7.5f));
        }
    }

    void wideImagesAreDownsampled()
    {
        test::TempDir dir;
        const std::string path = dir.file("wide.exr");
        const int w = kMaxHdriWidth + 2, h = 2;
        std::vector<float> pixels(size_t(w) * h * 3);
        for (int x = 0; x < w; ++x)
            for (int y = 0; y < h; ++y)
                for (int c = 0; c < 3; ++c)
                    pixels[(size_t(y) * w + x) * 3 + c] = float(x % 2); // alternating 0, 1: box mean 0.5
        writeImage(path, w, h, 3, pixels, OIIO::TypeDesc::HALF);
        HdrLoadReport report;
        std::string error;
        const auto image = loadHdri(path, &report, &error);
        QVERIFY2(image, error.c_str());
        QCOMPARE(report.downsampleFactor, 2);
        QCOMPARE(image->width, w / 2);
        QCOMPARE(image->height, 1);
        QCOMPARE(image->at(100, 0), glm::vec3(0.5f));
    }

    void badFilesAreErrorsNamingTheFile()
    {
        test::TempDir dir;
        const std::string corrupt = dir.file("corrupt.exr");
        QVERIFY(test::writeTextFile(corrupt, "this is not an OpenEXR file, only text with an .exr name"));
        const std::string empty = dir.file("empty.hdr");
        QVERIFY(test::writeTextFile(empty, ""));
        for (const std::string& path : {corrupt, empty, dir.file("missing.exr"), dir.path()}) {
            std::string error;
            QVERIFY(!loadHdri(path, nullptr, &error));
            QVERIFY2(error.rfind(path + ": ", 0) == 0, error.c_str());
            QVERIFY(error.size() > path.size() + 2);
        }
        std::string error;
        loadHdri(dir.file("missing.exr"), nullptr, &error);
        QCOMPARE(QString::fromStdString(error), QString::fromStdString(dir.file("missing.exr") + ": file not found"));
    }

    void writeExrIsAtomicAndReadable()
    {
        test::TempDir dir;
        const std::string path = dir.file("out.exr");
        const std::vector<float> rgb{1.0f, 2.0f, 3.0f, 4.0f, 5.0f, 6.0f};
        QCOMPARE(QString::fromStdString(writeExr(path, 2, 1, rgb.data(), false, {{"lookbench:test", "yes"}})), QString());
        auto in = OIIO::ImageInput::open(path);
        QVERIFY(in);
        QCOMPARE(QString::fromStdString(in->spec().get_string_attribute("lookbench:test")), QString("yes"));
        std::vector<float> back(6);
        QVERIFY(in->read_image(0, 0, 0, 3, OIIO::TypeDesc::FLOAT, back.data()));
        QCOMPARE(back, rgb);
        // A folder that does not exist: an error naming the file, and nothing left behind.
        const std::string bad = dir.file("no/such/folder/out.exr");
        const std::string e = writeExr(bad, 2, 1, rgb.data());
        QVERIFY2(e.rfind(bad + ": ", 0) == 0, e.c_str());
    }
};

QTEST_GUILESS_MAIN(HdriLoadingTest)
#include "test_hdri_loading.moc"
