// Bounded fuzzing of the loaders that had none (the glTF loader has test_gltf_fuzz): material JSON,
// HDRI and texture headers, OCIO configs and material archives. A valid file is mutated a fixed
// number of times with a fixed seed (a failure reproduces); every load must either succeed with
// finite values or fail with a message that names the file, never crash, hang or write outside its
// folder. Counts and run times are printed and quoted in docs/hostile-inputs.md. Run it under the
// sanitizer preset too.
#include "display/ocio_config.h"
#include "image/hdr_image.h"
#include "image/rgba_reader.h"
#include "material/material_archive.h"
#include "material/material_json.h"
#include "support/test_support.h"

#include <OpenImageIO/imageio.h>
#include <QElapsedTimer>
#include <QTest>

#include <filesystem>
#include <random>

using namespace lookbench;
namespace fs = std::filesystem;

namespace {

constexpr unsigned kSeed = 20261217;

// One mutation of `bytes`: flip bits, overwrite with an edge value, insert, delete, duplicate a span
// or truncate. `hot` bytes at the front (a header) are chosen more often.
std::string mutate(std::string bytes, std::mt19937& rng, size_t hot)
{
    if (bytes.empty())
        return bytes;
    auto at = [&](size_t n) {
        const bool header = hot > 0 && rng() % 3 != 0;
        return size_t(rng() % std::max<size_t>(1, header ? std::min(hot, n) : n));
    };
    static const char edges[] = {'\0', '\xff', '\x7f', '\x80', '9', '-', '"', '{', '[', ':', ','};
    switch (rng() % 6) {
    case 0:
        for (int i = 0, n = 1 + int(rng() % 4); i < n; ++i)
            bytes[at(bytes.size())] ^= char(1u << (rng() % 8));
        break;
    case 1:
        bytes[at(bytes.size())] = edges[rng() % sizeof edges];
        break;
    case 2:
        bytes.insert(at(bytes.size()), std::string(1 + rng() % 8, edges[rng() % sizeof edges]));
        break;
    case 3: {
        const size_t from = at(bytes.size());
        bytes.erase(from, 1 + rng() % 16);
        break;
    }
    case 4: {
        const size_t from = at(bytes.size()), n = std::min<size_t>(1 + rng() % 64, bytes.size() - from);
        bytes.insert(at(bytes.size()), bytes.substr(from, n));
        break;
    }
    default:
        bytes.resize(at(bytes.size()));
        break;
    }
    return bytes;
}

void writeBytes(const std::string& path, const std::string& bytes)
{
    test::writeTextFile(path, bytes);
}

void report(const char* what, int runs, int loaded, qint64 ms)
{
    std::printf("fuzz %-14s %5d mutations, %5d loaded, %5d refused, %6lld ms\n", what, runs, loaded, runs - loaded,
                (long long)ms);
}

// An error must start with the file's path and say something after it.
bool namesTheFile(const std::string& error, const std::string& path)
{
    return error.rfind(path + ": ", 0) == 0 && error.size() > path.size() + 2;
}

std::string imageFile(const std::string& path, int w, int h, int channels, OIIO::TypeDesc stored)
{
    std::vector<float> px(size_t(w) * h * channels);
    for (size_t i = 0; i < px.size(); ++i)
        px[i] = float(i % 17) / 16.0f;
    if (!test::writeImageFile(path, w, h, channels, stored.basetype, px))
        qFatal("cannot write %s", path.c_str());
    return test::readFileBytes(path);
}

} // namespace

class LoaderFuzzTest : public QObject {
    Q_OBJECT
private slots:
    void materialJson()
    {
        test::TempDir dir;
        const std::string valid = test::readFileBytes(test::resourcePath("presets/bricks.json"));
        QVERIFY(!valid.empty());
        std::mt19937 rng(kSeed);
        const std::string path = dir.file("m.json");
        int loaded = 0;
        const int runs = 20000;
        QElapsedTimer clock;
        clock.start();
        for (int i = 0; i < runs; ++i) {
            std::string bytes = valid;
            for (int n = 1 + int(rng() % 3); n > 0; --n)
                bytes = mutate(bytes, rng, 0);
            writeBytes(path, bytes);
            std::string error;
            const auto doc = loadMaterial(path, &error);
            if (doc) {
                ++loaded;
                const Material& m = doc->material;
                QVERIFY(std::isfinite(m.roughness) && m.roughness >= 0.0f && m.roughness <= 1.0f);
                QVERIFY(std::isfinite(m.baseColor.r) && std::isfinite(m.emissiveStrength));
                // What loads saves and loads again to the same material.
                QCOMPARE(saveMaterial(*doc, dir.file("again.json")), std::string());
                const auto again = loadMaterial(dir.file("again.json"), &error);
                QVERIFY2(again && again->material == m, error.c_str());
            } else {
                QVERIFY2(namesTheFile(error, path), error.c_str());
            }
        }
        report("material JSON", runs, loaded, clock.elapsed());
        QVERIFY(loaded > 0 && loaded < runs);
    }
    void imageHeaders()
    {
        test::TempDir dir;
        const std::pair<const char*, std::string> files[] = {
            {"png", imageFile(dir.file("v.png"), 8, 4, 4, OIIO::TypeDesc::UINT8)},
            {"exr", imageFile(dir.file("v.exr"), 8, 4, 3, OIIO::TypeDesc::HALF)},
            {"hdr", imageFile(dir.file("v.hdr"), 8, 4, 3, OIIO::TypeDesc::FLOAT)},
            {"jpg", imageFile(dir.file("v.jpg"), 8, 4, 3, OIIO::TypeDesc::UINT8)},
            {"tif", imageFile(dir.file("v.tif"), 8, 4, 2, OIIO::TypeDesc::UINT16)},
        };
        std::mt19937 rng(kSeed + 1);
        int runs = 0, loaded = 0;
        QElapsedTimer clock;
        clock.start();
        for (const auto& [ext, valid] : files) {
            const std::string path = dir.file(std::string("m.") + ext);
            for (int i = 0; i < 400; ++i, ++runs) {
                writeBytes(path, mutate(valid, rng, 128)); // most mutations land in the header
                std::string error;
                HdrLoadReport load;
                const auto hdri = loadHdri(path, &load, &error);
                if (hdri) {
                    ++loaded;
                    for (const auto& p : hdri->pixels)
                        for (int c = 0; c < 3; ++c)
                            QVERIFY(std::isfinite(p[c]) && p[c] >= 0.0f && p[c] <= kMaxHdriRadiance);
                } else {
                    QVERIFY2(namesTheFile(error, path), error.c_str());
                }
                // The texture reader, as material textures and glTF images use it.
                if (auto in = openImageUnassociated(path, &error)) {
                    RgbaImage image;
                    if (readRgba(*in, 4096, false, image).empty() && image.bytesPerChannel == 4) {
                        const float* t = reinterpret_cast<const float*>(image.texels.data());
                        for (size_t k = 0; k < image.texels.size() / 4; ++k)
                            QVERIFY(std::isfinite(t[k]));
                    }
                }
            }
        }
        report("image headers", runs, loaded, clock.elapsed());
        QVERIFY(loaded > 0 && loaded < runs);
    }
    void ocioConfigs()
    {
        test::TempDir dir;
        const std::string valid = test::readFileBytes(test::resourcePath("ocio/config.ocio"));
        QVERIFY(!valid.empty());
        std::mt19937 rng(kSeed + 2);
        const std::string path = dir.file("config.ocio");
        int loaded = 0;
        const int runs = 2000;
        QElapsedTimer clock;
        clock.start();
        for (int i = 0; i < runs; ++i) {
            writeBytes(path, mutate(mutate(valid, rng, 0), rng, 0));
            std::string error;
            const auto config = OcioConfig::loadFile(path, &error);
            if (config) {
                ++loaded;
                QVERIFY(!config->defaultDisplay().empty() || config->displays().empty());
            } else {
                QVERIFY2(namesTheFile(error, path), error.c_str());
            }
        }
        report("OCIO config", runs, loaded, clock.elapsed());
        QVERIFY(loaded > 0 && loaded < runs);
    }
    void materialArchives()
    {
        test::TempDir dir;
        MaterialDocument doc;
        doc.material.name = "Fuzzed";
        fs::create_directories(dir.file("src"));
        imageFile(dir.file("src/colour.png"), 4, 4, 3, OIIO::TypeDesc::UINT8);
        doc.material.texture(TextureSlot::BaseColor).path = dir.file("src/colour.png");
        QCOMPARE(exportMaterialArchive(doc, dir.file("valid.zip")), std::string());
        const std::string valid = test::readFileBytes(dir.file("valid.zip"));
        std::mt19937 rng(kSeed + 3);
        const std::string path = dir.file("fuzz/m.zip");
        int loaded = 0;
        const int runs = 2000;
        QElapsedTimer clock;
        clock.start();
        for (int i = 0; i < runs; ++i) {
            fs::remove_all(dir.file("fuzz"));
            writeBytes(path, mutate(valid, rng, 64));
            std::string error;
            const auto imported = importMaterialArchive(path, dir.file("fuzz/out"), &error);
            if (imported)
                ++loaded;
            else
                QVERIFY2(namesTheFile(error, path), error.c_str());
            // Nothing is written beside the archive except into the destination folder.
            for (const auto& e : fs::directory_iterator(dir.file("fuzz")))
                QVERIFY2(e.path().filename() == "m.zip" || e.path().filename() == "out", e.path().c_str());
        }
        report("archive", runs, loaded, clock.elapsed());
        QVERIFY(loaded > 0 && loaded < runs);
    }
};

QTEST_GUILESS_MAIN(LoaderFuzzTest)
#include "test_loader_fuzz.moc"
