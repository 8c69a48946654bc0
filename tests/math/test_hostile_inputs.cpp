// Hostile inputs at the loaders' mechanisms, without GL: JSON the parser throws on or nests without
// end, files that are FIFOs, devices or folders, images whose alpha or values would silently change
// the result, names at the file system's limits, and an interrupted write. Each message is asserted
// whole: it must name the file and the reason (docs/hostile-inputs.md lists them).
#include "core/atomic_file.h"
#include "core/file_names.h"
#include "core/input_file.h"
#include "core/interrupt_cleanup.h"
#include "display/ocio_config.h"
#include "gltf/gltf_loader.h"
#include "image/hdr_image.h"
#include "image/rgba_reader.h"
#include "material/material_archive.h"
#include "material/material_json.h"
#include "support/test_support.h"
#include "test_gltf_fixtures.h"

#include <OpenImageIO/imageio.h>
#include <QElapsedTimer>
#include <QTest>

#include <csignal>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

using namespace lookbench;

namespace {

// A PNG that is only a signature, an IHDR chunk claiming width x height (16-bit RGBA) and a token
// IDAT chunk (libpng reads the header up to the first IDAT), each with its CRC.
std::string pngHeaderClaiming(std::uint32_t width, std::uint32_t height)
{
    auto be32 = [](std::uint32_t v) {
        return std::string{char(v >> 24), char(v >> 16), char(v >> 8), char(v)};
    };
    auto chunk = [&](const std::string& typeAndData) {
        std::uint32_t crc = 0xFFFFFFFFu;
        for (unsigned char c : typeAndData) {
            crc ^= c;
            for (int k = 0; k < 8; ++k)
                crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
        }
        return be32(std::uint32_t(typeAndData.size() - 4)) + typeAndData + be32(crc ^ 0xFFFFFFFFu);
    };
    return std::string("\x89PNG\r\n\x1a\n", 8) + chunk("IHDR" + be32(width) + be32(height) + std::string{16, 6, 0, 0, 0}) +
           chunk("IDAT" + std::string("\x78\x9c", 2)) + chunk("IEND");
}

std::string materialError(const std::string& path, const std::string& text)
{
    test::writeTextFile(path, text);
    std::string error;
    const auto doc = loadMaterial(path, &error);
    return doc ? std::string("(loaded)") : error;
}

void writeImage(const std::string& path, int w, int h, int channels, OIIO::TypeDesc type, const void* pixels,
                OIIO::TypeDesc stored)
{
    const size_t count = size_t(w) * size_t(h) * size_t(channels);
    std::vector<float> values(count);
    for (size_t i = 0; i < count; ++i)
        values[i] = type == OIIO::TypeDesc::UINT8 ? float(static_cast<const std::uint8_t*>(pixels)[i]) / 255.0f
                                                  : static_cast<const float*>(pixels)[i];
    QVERIFY(test::writeImageFile(path, w, h, channels, stored.basetype, values));
}

std::string makeFifo(const test::TempDir& dir, const std::string& name)
{
    const std::string path = dir.file(name);
    if (::mkfifo(path.c_str(), 0600) != 0)
        qFatal("mkfifo failed");
    return path;
}

} // namespace

class HostileInputsTest : public QObject {
    Q_OBJECT
private slots:
    // --- Crashes: every exception the JSON parser throws, and nesting without end ---
    void numberOutsideTheDoubleRangeIsAnError()
    {
        test::TempDir dir;
        const std::string m = dir.file("m.json");
        QCOMPARE(materialError(m, "{\"schemaVersion\": 1, \"roughness\": 1e400}"),
                 m + ": line 1, column 35: the number 1e400 is outside the range of a double");
        QCOMPARE(materialError(m, "{\"schemaVersion\": 1,\n \"mine\": [-1e400]}"),
                 m + ": line 2, column 11: the number -1e400 is outside the range of a double");
    }
    void deepNestingIsRefusedBeforeTheParse()
    {
        test::TempDir dir;
        const std::string m = dir.file("m.json");
        const std::string deep = "{\"schemaVersion\": 1, \"x\": " + std::string(100000, '[') + std::string(100000, ']') + "}";
        QCOMPARE(materialError(m, deep), m + ": the JSON nests 100001 levels deep, more than the limit of 128");
        const std::string objects = [] {
            std::string s = "{\"schemaVersion\": 1, \"x\": ";
            for (int i = 0; i < 100000; ++i)
                s += "{\"a\": ";
            s += "1" + std::string(100000, '}') + "}";
            return s;
        }();
        QCOMPARE(materialError(m, objects), m + ": the JSON nests 100001 levels deep, more than the limit of 128");
        // Deep but within the limit: kept as an unknown field and loaded.
        QCOMPARE(materialError(m, "{\"schemaVersion\": 1, \"x\": " + std::string(100, '[') + std::string(100, ']') + "}"),
                 std::string("(loaded)"));
    }
    void nulByteIsAnError()
    {
        test::TempDir dir;
        const std::string m = dir.file("m.json");
        QCOMPARE(materialError(m, std::string("{\"schemaVersion\": 1}\0{\"roughness\": 2}", 37)),
                 m + ": line 1, column 21: a NUL byte (a JSON file is text)");
    }
    void messagesSayWhatTheValueIs()
    {
        test::TempDir dir;
        const std::string m = dir.file("m.json");
        QCOMPARE(materialError(m, "{\"schemaVersion\": 1, \"name\": []}"), m + ": name: expected a string, got an array");
        QCOMPARE(materialError(m, "{\"schemaVersion\": 1, \"name\": {}}"), m + ": name: expected a string, got an object");
        QCOMPARE(materialError(m, "{\"schemaVersion\": 1, \"parallaxMinSteps\": 18446744073709551615}"),
                 m + ": parallaxMinSteps: must be in [1, 256], got 18446744073709551615");
        QCOMPARE(materialError(m, "{\"schemaVersion\": 18446744073709551615}"),
                 m + ": schemaVersion: version 18446744073709551615 is newer than this Lookbench reads (up to 2); "
                     "update Lookbench");
    }

    // --- Hangs: only regular files are opened, and no more than a stated size is read ---
    void fifosDevicesAndFoldersAreRefusedAtOnce()
    {
        test::TempDir dir;
        const std::string fifo = makeFifo(dir, "pipe");
        QElapsedTimer clock;
        clock.start();
        std::string error;
        const std::string notRegular = ": is not a regular file (a FIFO, device or socket)";
        QVERIFY(!loadMaterial(fifo, &error));
        QCOMPARE(QString::fromStdString(error), QString::fromStdString(fifo + notRegular));
        QVERIFY(!loadMaterial("/dev/zero", &error));
        QCOMPARE(QString::fromStdString(error), QString::fromStdString("/dev/zero" + notRegular));
        QVERIFY(!loadHdri(fifo, nullptr, &error));
        QCOMPARE(QString::fromStdString(error), QString::fromStdString(fifo + notRegular));
        QVERIFY(!loadHdri("/dev/urandom", nullptr, &error));
        QCOMPARE(QString::fromStdString(error), QString::fromStdString("/dev/urandom" + notRegular));
        QVERIFY(!loadGltf(fifo, GltfLoadOptions{}, &error));
        QCOMPARE(QString::fromStdString(error), QString::fromStdString(fifo + notRegular));
        QVERIFY(!OcioConfig::loadFile(fifo, &error));
        QCOMPARE(QString::fromStdString(error), QString::fromStdString(fifo + notRegular));
        QVERIFY(!importMaterialArchive(fifo, dir.file("out"), &error));
        QCOMPARE(QString::fromStdString(error), QString::fromStdString(fifo + notRegular));
        QVERIFY(!loadHdri(dir.path(), nullptr, &error));
        QCOMPARE(QString::fromStdString(error), QString::fromStdString(dir.path() + ": is a folder, not a file"));
        QVERIFY(clock.elapsed() < 10000);
    }
    void sizeLimitIsStated()
    {
        test::TempDir dir;
        const std::string big = dir.file("big.json");
        test::writeTextFile(big, "{");
        QCOMPARE(::truncate(big.c_str(), off_t(65) << 20), 0);
        std::string error;
        QVERIFY(!loadMaterial(big, &error));
        QCOMPARE(QString::fromStdString(error), QString::fromStdString(big + ": is 65 MiB, more than the 64 MiB limit for a material file"));
        QCOMPARE(checkInputFile(big, InputKind::Model), std::string());
    }
    void unreadableTexturesSayWhy()
    {
        test::TempDir dir;
        const std::string m = dir.file("m.json");
        test::writeTextFile(dir.file("folder/keep"), "");
        test::writeTextFile(m, "{\"schemaVersion\": 1, \"textures\": {\"normal\": {\"path\": \"folder\"}, "
                               "\"height\": {\"path\": \"/dev/zero\"}, \"orm\": {\"path\": \"gone.png\"}}}");
        std::string error;
        const auto doc = loadMaterial(m, &error);
        QVERIFY2(doc, error.c_str());
        QCOMPARE(doc->missingTextures.size(), size_t(3));
        std::vector<std::string> lines;
        for (const auto& missing : doc->missingTextures)
            lines.push_back(describeMissingTexture(missing));
        QCOMPARE(lines, (std::vector<std::string>{
                            "textures.orm: " + dir.file("gone.png") + ": file not found",
                            "textures.normal: " + dir.file("folder") + ": is a folder, not a file",
                            "textures.height: /dev/zero: is not a regular file (a FIFO, device or socket)"}));
    }

    // --- Silently wrong: alpha, huge values ---
    void alphaNeverDarkensColour()
    {
        test::TempDir dir;
        // Grey 128 with alpha 10: premultiplied it would read as 128 * 10 / 255 = 5.
        const std::vector<std::uint8_t> greyAlpha = {128, 10, 128, 10, 128, 10, 128, 10};
        writeImage(dir.file("ga.png"), 2, 2, 2, OIIO::TypeDesc::UINT8, greyAlpha.data(), OIIO::TypeDesc::UINT8);
        HdrLoadReport report;
        std::string error;
        const auto hdri = loadHdri(dir.file("ga.png"), &report, &error);
        QVERIFY2(hdri, error.c_str());
        QCOMPARE(hdri->at(0, 0).r, srgbToLinear(128.0f / 255.0f));

        const std::vector<std::uint8_t> rgba = {200, 100, 50, 26};
        writeImage(dir.file("rgba.png"), 1, 1, 4, OIIO::TypeDesc::UINT8, rgba.data(), OIIO::TypeDesc::UINT8);
        auto in = openImageUnassociated(dir.file("rgba.png"), &error);
        QVERIFY2(in, error.c_str());
        RgbaImage image;
        QCOMPARE(readRgba(*in, 16384, false, image), std::string());
        QCOMPARE(std::vector<std::uint8_t>(image.texels.begin(), image.texels.end()), rgba);
    }
    void radianceNearTheFloatMaximumIsClamped()
    {
        test::TempDir dir;
        const std::vector<float> px = {3e38f, 3e38f, 3e38f, 1.0f, 2.0f, 3.0f, 1e9f, 5e8f, 0.0f, 1e10f, 1.0f, 1.0f};
        writeImage(dir.file("max.exr"), 4, 1, 3, OIIO::TypeDesc::FLOAT, px.data(), OIIO::TypeDesc::FLOAT);
        HdrLoadReport report;
        std::string error;
        const auto hdri = loadHdri(dir.file("max.exr"), &report, &error);
        QVERIFY2(hdri, error.c_str());
        QCOMPARE(report.clampedCount, 4LL);
        QCOMPARE(hdri->at(0, 0), glm::vec3(kMaxHdriRadiance));
        QCOMPARE(hdri->at(2, 0), glm::vec3(1e9f, 5e8f, 0.0f));
        QCOMPARE(report.maxValue, kMaxHdriRadiance);
        QVERIFY(std::find(report.notes.begin(), report.notes.end(),
                          "clamped 4 channel values above 1e9 to 1e9 (the radiance limit)") != report.notes.end());
        double sum = 0.0; // any sum over the image stays finite in float
        float floatSum = 0.0f;
        for (const auto& p : hdri->pixels)
            for (int c = 0; c < 3; ++c) {
                sum += p[c];
                floatSum += p[c] * p[c] * 1e10f;
            }
        QVERIFY(std::isfinite(sum) && std::isfinite(floatSum));
    }
    void nonFiniteTextureTexelsAreZeroedAndCounted()
    {
        test::TempDir dir;
        const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
        const std::vector<float> px = {nan, 0.5f, inf, 1.0f, 0.25f, -inf};
        writeImage(dir.file("t.exr"), 2, 1, 3, OIIO::TypeDesc::FLOAT, px.data(), OIIO::TypeDesc::FLOAT);
        std::string error;
        auto in = openImageUnassociated(dir.file("t.exr"), &error);
        QVERIFY2(in, error.c_str());
        RgbaImage image;
        QCOMPARE(readRgba(*in, 16384, false, image), std::string());
        const float* t = reinterpret_cast<const float*>(image.texels.data());
        QCOMPARE(std::vector<float>(t, t + 8), (std::vector<float>{0.0f, 0.5f, 0.0f, 1.0f, 1.0f, 0.25f, 0.0f, 1.0f}));
        QCOMPARE(image.notes(16384), std::vector<std::string>{"set 3 NaN or Inf channel values to 0"});
    }
    void texturesBeyondTheLimitAreReducedWithANote()
    {
        test::TempDir dir;
        std::vector<std::uint8_t> px(10 * 4 * 3);
        for (size_t i = 0; i < px.size(); ++i)
            px[i] = std::uint8_t((i / 3) % 2 ? 200 : 100); // columns alternate 100 / 200
        writeImage(dir.file("wide.png"), 10, 4, 3, OIIO::TypeDesc::UINT8, px.data(), OIIO::TypeDesc::UINT8);
        std::string error;
        auto in = openImageUnassociated(dir.file("wide.png"), &error);
        QVERIFY2(in, error.c_str());
        RgbaImage image;
        QCOMPARE(readRgba(*in, 4, false, image), std::string());
        QCOMPARE(image.width, 3); // factor 3 = ceil(10 / 4): 10/3 = 3 columns, 4/3 = 1 row
        QCOMPARE(image.height, 1);
        QCOMPARE(int(image.texels[0]), 133); // mean of 100, 200, 100 over three rows
        QCOMPARE(image.notes(4), std::vector<std::string>{"reduced 3x from 10x4 to 3x1 to fit the GPU limit of 4 per side"});
    }

    // --- Messages: claimed sizes, glTF references of the wrong type, URIs that are folders ---
    void aHugeClaimedImageIsRefusedWithItsSize()
    {
        test::TempDir dir;
        test::writeTextFile(dir.file("huge.png"), pngHeaderClaiming(60000, 60000));
        std::string error;
        QVERIFY(!loadHdri(dir.file("huge.png"), nullptr, &error));
        QCOMPARE(QString::fromStdString(error),
                 QString::fromStdString(dir.file("huge.png") + ": image of 60000x60000 exceeds 32768 pixels per side"));
        auto in = openImageUnassociated(dir.file("huge.png"), &error);
        QVERIFY2(in, error.c_str());
        RgbaImage image;
        QCOMPARE(readRgba(*in, 16384, false, image), std::string("the image is 60000x60000, more than 32768 pixels per side"));
    }
    void gltfTextureReferencesOfTheWrongTypeAreNamed()
    {
        test::TempDir dir;
        gltftest::Builder b = gltftest::quadModel();
        gltftest::writePng(dir.file("t.png"), 2, 2, std::vector<std::uint8_t>(16, 200));
        b.add("images", {{"uri", "t.png"}});
        b.add("textures", {{"source", 0}});
        b.add("materials", {{"name", "Red"},
                            {"pbrMetallicRoughness", {{"baseColorTexture", {{"index", "0"}}}, {"metallicRoughnessTexture", 0}}},
                            {"extras", {{"myTexture", 5}}}});
        b.doc["meshes"][0]["primitives"][0]["material"] = 0;
        std::string error;
        const auto model = loadGltf(b.write(dir.path(), "wrong"), {}, &error);
        QVERIFY2(model, error.c_str());
        auto has = [&](const std::string& line) {
            return std::find(model->warnings.begin(), model->warnings.end(), line) != model->warnings.end();
        };
        QVERIFY(has("material 0 ('Red'): pbrMetallicRoughness.baseColorTexture.index must be an integer (it is a "
                    "string); the texture is left out"));
        QVERIFY(has("material 0 ('Red'): pbrMetallicRoughness.metallicRoughnessTexture must be an object (it is a "
                    "number); the texture is left out"));
        for (const auto& w : model->warnings)
            QVERIFY2(w.find("myTexture") == std::string::npos, w.c_str()); // extras are the author's own
    }
    void gltfImageUriThatIsAFolderSaysSo()
    {
        test::TempDir dir;
        std::filesystem::create_directories(dir.file("tex.png"));
        gltftest::Builder b = gltftest::quadModel();
        b.add("images", {{"uri", "tex.png"}});
        b.add("textures", {{"source", 0}});
        b.add("materials", {{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}});
        b.doc["meshes"][0]["primitives"][0]["material"] = 0;
        std::string error;
        const auto model = loadGltf(b.write(dir.path(), "folder"), {}, &error);
        QVERIFY2(model, error.c_str());
        std::string all;
        for (const auto& w : model->warnings)
            all += w + "\n";
        QCOMPARE(QString::fromStdString(all),
                 QString("image 0 ('tex.png') was not loaded ('tex.png': is a folder, not a file); the base colour "
                         "texture of material 0 left out\n")); // once, and nothing about memory

    }

    void gltfImageAndBufferUrisThatAreFifosNeverBlock()
    {
        test::TempDir dir;
        const std::string fifo = makeFifo(dir, "afifo");
        gltftest::Builder b = gltftest::quadModel();
        b.add("images", {{"uri", "afifo"}});
        b.add("textures", {{"source", 0}});
        b.add("materials", {{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}});
        b.doc["meshes"][0]["primitives"][0]["material"] = 0;
        QElapsedTimer clock;
        clock.start();
        std::string error;
        const auto model = loadGltf(b.write(dir.path(), "img"), {}, &error);
        QVERIFY2(model, error.c_str());
        QCOMPARE(model->warnings, std::vector<std::string>{"image 0 ('afifo') was not loaded ('afifo': is not a regular "
                                                           "file (a FIFO, device or socket)); the base colour texture "
                                                           "of material 0 left out"});
        const std::string withBuffer = gltftest::quadModel().write(dir.path(), "buf", gltftest::Container::ExternalBin);
        std::filesystem::remove(dir.file("buf.bin"));
        makeFifo(dir, "buf.bin");
        QVERIFY(!loadGltf(withBuffer, {}, &error));
        QVERIFY2(error.find("is not a regular file (a FIFO, device or socket)") != std::string::npos, error.c_str());
        QVERIFY(clock.elapsed() < 10000);
    }
    void ocioLutsThatAreFifosOrDevicesAreRefused()
    {
        test::TempDir dir;
        makeFifo(dir, "lut.spi1d");
        const std::string config = "ocio_profile_version: 2\nsearch_path: \".\"\nroles:\n  default: lin\n"
                                   "  scene_linear: lin\n  data: raw\ndisplays:\n  sRGB:\n"
                                   "    - !<View> {name: Standard, colorspace: disp}\ncolorspaces:\n"
                                   "  - !<ColorSpace>\n    name: lin\n  - !<ColorSpace>\n    name: raw\n"
                                   "    isdata: true\n  - !<ColorSpace>\n    name: disp\n"
                                   "    from_scene_reference: !<GroupTransform> {children: [!<FileTransform> {src: LUT}]}\n";
        auto with = [&](const std::string& lut) {
            std::string text = config;
            text.replace(text.find("LUT"), 3, lut);
            test::writeTextFile(dir.file("c.ocio"), text);
            std::string error;
            return OcioConfig::loadFile(dir.file("c.ocio"), &error) ? std::string("(loaded)") : error;
        };
        QCOMPARE(QString::fromStdString(with("lut.spi1d")),
                 QString::fromStdString(dir.file("c.ocio") + ": LUT 'lut.spi1d' (" + dir.file("lut.spi1d") +
                                        "): is not a regular file (a FIFO, device or socket)"));
        QCOMPARE(QString::fromStdString(with("/dev/zero")),
                 QString::fromStdString(dir.file("c.ocio") +
                                        ": LUT '/dev/zero' (/dev/zero): is not a regular file (a FIFO, device or socket)"));
    }
    void headersClaimingMorePixelsThanAllowedAreRefusedAtOnce()
    {
        test::TempDir dir;
        test::writeTextFile(dir.file("lie.png"), pngHeaderClaiming(30000, 30000));
        QElapsedTimer clock;
        clock.start();
        std::string error;
        QVERIFY(!loadHdri(dir.file("lie.png"), nullptr, &error, HdrLoadOptions{0, false})); // as `tonemap` reads
        QCOMPARE(QString::fromStdString(error),
                 QString::fromStdString(dir.file("lie.png") + ": the image is 30000x30000 (900 million pixels), more "
                                                              "than the 268 million an image read whole may have"));
        auto in = openImageUnassociated(dir.file("lie.png"), &error);
        QVERIFY2(in, error.c_str());
        RgbaImage image;
        QCOMPARE(readRgba(*in, 16384, false, image),
                 std::string("the image is 30000x30000 (900 million pixels), more than the 268 million a texture may have"));
        QVERIFY(clock.elapsed() < 5000);
    }
    void integersBeyond64BitsAndNulInPathsAreNamed()
    {
        test::TempDir dir;
        const std::string m = dir.file("m.json");
        QCOMPARE(materialError(m, "{\"schemaVersion\": 1, \"parallaxMinSteps\": 18446744073709551616}"),
                 m + ": parallaxMinSteps: must be in [1, 256], got an integer beyond 64 bits");
        QCOMPARE(materialError(m, "{\"schemaVersion\": 1, \"parallaxMinSteps\": -9223372036854775809}"),
                 m + ": parallaxMinSteps: must be in [1, 256], got an integer beyond 64 bits");
        QCOMPARE(materialError(m, "{\"schemaVersion\": 1, \"textures\": {\"normal\": {\"path\": \"a\\u0000b.png\"}}}"),
                 m + ": textures.normal.path: contains a NUL character");
        QCOMPARE(checkInputFile(std::string("a\0b", 3), InputKind::Texture), std::string("the file name contains a NUL character"));
    }
    void outputsAreCheckedBeforeTheWork()
    {
        test::TempDir dir;
        QCOMPARE(checkOutputFile(dir.path()), std::string("is a folder, not a file"));
        QCOMPARE(checkOutputFile(dir.file(std::string(256, 'x'))), std::string("the file name is longer than 255 bytes"));
        QCOMPARE(checkOutputFile(dir.file("no/x.png")), "the folder " + dir.file("no") + " does not exist");
        QCOMPARE(checkOutputFile(""), std::string("no file name given"));
        QCOMPARE(checkOutputFile(dir.file("ok.png")), std::string());
        QCOMPARE(writeFileAtomically(dir.path(), "x"), dir.path() + ": is a folder, not a file");
    }

    // --- Messages: repeats collapsed ---
    void repeatedGltfWarningsAreCollapsed()
    {
        std::vector<std::string> warnings;
        for (int i = 0; i < 200000; ++i)
            warnings.push_back("accessor " + std::to_string(i) + " of 'Leaf" + std::to_string(i) + "' is out of range");
        warnings.push_back("accessor 5 of 'Leaf5' is out of range"); // an exact repeat
        warnings.push_back("the default scene 3 does not exist; scene 0 is shown");
        QElapsedTimer clock;
        clock.start();
        collapseRepeatedWarnings(warnings);
        QVERIFY(clock.elapsed() < 5000);
        std::vector<std::string> same(5, "image 0 ('adir') was not loaded");
        collapseRepeatedWarnings(same);
        QCOMPARE(same, (std::vector<std::string>{"image 0 ('adir') was not loaded", "... and 4 more like it"}));
        QCOMPARE(warnings, (std::vector<std::string>{"accessor 0 of 'Leaf0' is out of range",
                                                     "accessor 1 of 'Leaf1' is out of range",
                                                     "accessor 2 of 'Leaf2' is out of range",
                                                     "... and 199998 more like it",
                                                     "the default scene 3 does not exist; scene 0 is shown"}));
    }

    // --- Outputs: names at the limits, interrupted writes ---
    void outputExtensionsIgnoreCaseAndADotNameIsAName()
    {
        QCOMPARE(lowerExtension("out/X.EXR"), std::string(".exr"));
        QCOMPARE(lowerExtension("out/.png"), std::string(".png"));
        QCOMPARE(nameWithoutExtension("out/.png"), std::string());
        QCOMPARE(lowerExtension("out/noext"), std::string());
        QCOMPARE(temporaryPathFor("out/.png").filename().string().substr(0, 6), std::string("..tmp-"));
        QCOMPARE(temporaryPathFor("out/.png").extension().string(), std::string(".png"));
    }
    void longNamesKeepTheirTemporaryNameWithinNameMax()
    {
        test::TempDir dir;
        const std::string name = std::string(246, 'n') + ".json"; // 251 bytes
        const std::string path = dir.file(name);
        QVERIFY(temporaryPathFor(path).filename().string().size() <= kMaxFileNameBytes);
        QCOMPARE(temporaryPathFor(path).extension().string(), std::string(".json"));
        QCOMPARE(writeFileAtomically(path, "{}"), std::string());
        QCOMPARE(test::readFileBytes(path), std::string("{}"));
        // Multi-byte characters are never cut in half.
        std::string wide;
        for (int i = 0; i < 120; ++i)
            wide += "\xC3\xA9"; // é
        const std::string cut = temporaryPathFor(dir.file(wide + ".png")).filename().string();
        QVERIFY(cut.size() <= kMaxFileNameBytes);
        QVERIFY(QString::fromUtf8(cut.c_str()).toUtf8().toStdString() == cut);
    }
    void anInterruptRemovesRegisteredTemporaries()
    {
        test::TempDir dir;
        const std::string file = dir.file(".half-written.tmp-1-0.exr");
        const std::string folder = dir.file(".bake.tmp-1-1");
        const pid_t child = ::fork();
        if (child == 0) {
            installInterruptCleanup();
            test::writeTextFile(file, "partial");
            test::writeTextFile(folder + "/irradiance.exr", "partial");
            CleanupOnInterrupt a(file), b(folder);
            ::kill(::getpid(), SIGTERM);
            ::pause();
            ::_exit(0); // not reached: the signal ends the process
        }
        int status = 0;
        QCOMPARE(::waitpid(child, &status, 0), child);
        QVERIFY(WIFSIGNALED(status));
        QCOMPARE(WTERMSIG(status), SIGTERM);
        QVERIFY(!std::filesystem::exists(file));
        QVERIFY(!std::filesystem::exists(folder));
    }
};

QTEST_GUILESS_MAIN(HostileInputsTest)
#include "test_hostile_inputs.moc"
