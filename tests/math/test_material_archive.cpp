// Material folder and .zip export/import: round trips keep factors, unknown fields and texture bytes;
// missing textures, unsafe entries and broken archives are refused with the reason.
#include "material/material_archive.h"
#include "support/test_support.h"

#include <QTest>
#include <zip.h>

#include <filesystem>

using namespace lookbench;
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// A document whose four texture files exist (contents are distinct bytes: archives copy, never decode).
MaterialDocument sampleDocument(const test::TempDir& dir)
{
    MaterialDocument doc;
    Material& m = doc.material;
    m.name = "Archived";
    m.baseColor = {0.25f, 0.5f, 0.75f};
    m.roughness = 0.3f;
    m.parallaxScale = 0.03f;
    m.uvTiling = {2.0f, 4.0f};
    const std::pair<TextureSlot, const char*> files[] = {{TextureSlot::BaseColor, "src/colour.png"},
                                                         {TextureSlot::Orm, "src/orm.png"},
                                                         {TextureSlot::Normal, "src/normal.png"},
                                                         {TextureSlot::Height, "src/deep/height.png"}};
    for (const auto& [slot, name] : files) {
        test::writeTextFile(dir.file(name), std::string("bytes of ") + name + std::string(300, char(int(slot) + 1)));
        m.texture(slot).path = dir.file(name);
    }
    doc.unknownFields = json{{"author", "tester"}, {"textures", {{"baseColor", {{"note", "kept"}}}}}};
    return doc;
}

// The imported copy equals the original except that textures now live in the archive's folder.
void verifyImported(const MaterialDocument& original, const MaterialDocument& imported, const fs::path& root)
{
    Material expected = original.material;
    for (size_t i = 0; i < kTextureSlotCount; ++i) {
        TextureRef& t = expected.textures[i];
        if (t.empty())
            continue;
        const std::string inArchive = (root / "textures" / (std::string(textureSlotName(TextureSlot(i))) + ".png")).string();
        QCOMPARE(test::readFileBytes(inArchive), test::readFileBytes(t.path));
        t.path = inArchive;
    }
    QVERIFY(imported.material == expected);
    QVERIFY2(imported.unknownFields == original.unknownFields, imported.unknownFields.dump().c_str());
    QVERIFY(imported.missingTextures.empty());
}

std::string makeZip(const fs::path& path, const std::vector<std::pair<std::string, std::string>>& entries)
{
    int code = 0;
    zip_t* z = zip_open(path.c_str(), ZIP_CREATE | ZIP_TRUNCATE, &code);
    if (!z)
        return "zip_open failed";
    for (const auto& [name, data] : entries)
        zip_file_add(z, name.c_str(), zip_source_buffer(z, data.data(), data.size(), 0), 0);
    return zip_close(z) == 0 ? std::string() : std::string("zip_close failed");
}

} // namespace

class MaterialArchiveTest : public QObject {
    Q_OBJECT
private slots:
    void folderRoundTrip()
    {
        test::TempDir dir;
        const MaterialDocument doc = sampleDocument(dir);
        QCOMPARE(exportMaterialFolder(doc, dir.file("out")), std::string());
        const json written = json::parse(test::readFileBytes(dir.file("out/material.json")));
        QVERIFY2(written["textures"]["height"]["path"] == "textures/height.png", written.dump().c_str());
        std::string error;
        const auto imported = importMaterialFolder(dir.file("out"), &error);
        QVERIFY2(imported, error.c_str());
        verifyImported(doc, *imported, dir.file("out"));
    }

    void zipRoundTrip()
    {
        test::TempDir dir;
        const MaterialDocument doc = sampleDocument(dir);
        QCOMPARE(exportMaterialArchive(doc, dir.file("m.zip")), std::string());
        std::string error;
        const auto imported = importMaterialArchive(dir.file("m.zip"), dir.file("unpacked"), &error);
        QVERIFY2(imported, error.c_str());
        verifyImported(doc, *imported, dir.file("unpacked"));
        // Textures are stored, not deflated again.
        int code = 0;
        zip_t* z = zip_open(dir.file("m.zip").c_str(), ZIP_RDONLY, &code);
        QVERIFY(z);
        zip_stat_t st;
        QCOMPARE(zip_stat(z, "textures/orm.png", 0, &st), 0);
        QCOMPARE(int(st.comp_method), ZIP_CM_STORE);
        zip_discard(z);
    }

    void exportRefusesMissingTextureAndKeepsTheOldArchive()
    {
        test::TempDir dir;
        MaterialDocument doc = sampleDocument(dir);
        QCOMPARE(exportMaterialArchive(doc, dir.file("m.zip")), std::string());
        const std::string before = test::readFileBytes(dir.file("m.zip"));
        doc.material.texture(TextureSlot::Normal).path = dir.file("src/gone.png");
        const std::string error = exportMaterialArchive(doc, dir.file("m.zip"));
        QCOMPARE(error, dir.file("m.zip") + ": textures.normal: " + dir.file("src/gone.png") + ": file not found");
        QCOMPARE(test::readFileBytes(dir.file("m.zip")), before);
        QVERIFY(exportMaterialFolder(doc, dir.file("f")).find("textures.normal: " + dir.file("src/gone.png") + ": file not found") != std::string::npos);
    }

    void importRefusesEntriesOutsideTheDestination()
    {
        test::TempDir dir;
        QCOMPARE(makeZip(dir.file("evil.zip"), {{"material.json", R"({"schemaVersion": 1})"}, {"../escaped.txt", "x"}}),
                 std::string());
        std::string error;
        QVERIFY(!importMaterialArchive(dir.file("evil.zip"), dir.file("dest"), &error));
        QCOMPARE(error, dir.file("evil.zip") +
                            ": entry \"../escaped.txt\": refused, it would be written outside the destination folder");
        QVERIFY(!fs::exists(dir.file("escaped.txt")));
        QVERIFY(!fs::exists(dir.file("dest/material.json"))); // nothing written before the check
        QCOMPARE(makeZip(dir.file("abs.zip"), {{"material.json", "{}"}, {"/tmp/abs.txt", "x"}}), std::string());
        QVERIFY(!importMaterialArchive(dir.file("abs.zip"), dir.file("dest"), &error));
        QVERIFY2(error.find("refused") != std::string::npos, error.c_str());
    }

    void importRefusesLinksAndLeavesNothing()
    {
        test::TempDir dir;
        const std::string zipPath = dir.file("link.zip");
        int code = 0;
        zip_t* z = zip_open(zipPath.c_str(), ZIP_CREATE | ZIP_TRUNCATE, &code);
        QVERIFY(z);
        const std::string json = R"({"schemaVersion": 1})", target = "/etc/passwd";
        zip_file_add(z, "material.json", zip_source_buffer(z, json.data(), json.size(), 0), 0);
        const zip_int64_t link =
            zip_file_add(z, "textures/baseColor.png", zip_source_buffer(z, target.data(), target.size(), 0), 0);
        QVERIFY(link >= 0);
        // What `zip --symlinks` stores: the Unix mode S_IFLNK | 0777 in the high half, the target as data.
        QCOMPARE(zip_file_set_external_attributes(z, zip_uint64_t(link), 0, ZIP_OPSYS_UNIX, (0120777u << 16)), 0);
        QCOMPARE(zip_close(z), 0);
        std::string error;
        QVERIFY(!importMaterialArchive(zipPath, dir.file("dest"), &error));
        QCOMPARE(error, zipPath + ": entry \"textures/baseColor.png\": refused, it is a symbolic link");
        QVERIFY(!fs::exists(dir.file("dest/material.json")));
        QCOMPARE(makeZip(dir.file("drive.zip"), {{"material.json", "{}"}, {"C:/Windows/x.txt", "x"}}), std::string());
        QVERIFY(!importMaterialArchive(dir.file("drive.zip"), dir.file("dest"), &error));
        QVERIFY2(error.find("outside the destination folder") != std::string::npos, error.c_str());
    }

    void corruptEntryRemovesWhatWasExtracted()
    {
        // The entries' names and the material are fine, so extraction starts; the second entry's data
        // fails its CRC. material.json, written first, and the textures folder are removed again.
        test::TempDir dir;
        std::string noise(60000, '\0');
        unsigned state = 12345;
        for (char& c : noise)
            c = char((state = state * 1103515245u + 12345u) >> 24);
        QCOMPARE(
            makeZip(dir.file("c.zip"), {{"material.json", R"({"schemaVersion": 1})"}, {"textures/noise.png", noise}}),
            std::string());
        std::string bytes = test::readFileBytes(dir.file("c.zip"));
        QVERIFY(bytes.size() > 60000);
        for (size_t i = bytes.size() / 2; i < bytes.size() / 2 + 64; ++i)
            bytes[i] = char(~bytes[i]);
        QVERIFY(test::writeTextFile(dir.file("c.zip"), bytes));
        QVERIFY(test::writeTextFile(dir.file("dest/keep.txt"), "the user's own file"));
        std::string error;
        QVERIFY(!importMaterialArchive(dir.file("c.zip"), dir.file("dest"), &error));
        QVERIFY2(error.find("textures/noise.png") != std::string::npos, error.c_str());
        QVERIFY(!fs::exists(dir.file("dest/material.json")));
        QVERIFY(!fs::exists(dir.file("dest/textures")));
        QCOMPARE(test::readFileBytes(dir.file("dest/keep.txt")), std::string("the user's own file"));
    }

    void importRefusesBrokenArchives()
    {
        test::TempDir dir;
        test::writeTextFile(dir.file("junk.zip"), "this is not a zip file at all");
        std::string error;
        QVERIFY(!importMaterialArchive(dir.file("junk.zip"), dir.file("d"), &error));
        QVERIFY2(error.find(dir.file("junk.zip") + ": not a readable .zip archive") == 0, error.c_str());
        QCOMPARE(makeZip(dir.file("empty.zip"), {{"readme.txt", "no material"}}), std::string());
        QVERIFY(!importMaterialArchive(dir.file("empty.zip"), dir.file("d"), &error));
        QCOMPARE(error, dir.file("empty.zip") + ": no material.json at the top of the archive");
        QVERIFY(!importMaterialArchive(dir.file("none.zip"), dir.file("d"), &error));
        QCOMPARE(error, dir.file("none.zip") + ": file not found");
        // A broken material inside is reported as the extracted file's field error.
        QCOMPARE(makeZip(dir.file("bad.zip"), {{"material.json", R"({"schemaVersion": 1, "metallic": "no"})"}}),
                 std::string());
        QVERIFY(!importMaterialArchive(dir.file("bad.zip"), dir.file("d"), &error));
        QVERIFY2(error.find("material.json: metallic: expected a number") != std::string::npos, error.c_str());
    }
};

QTEST_GUILESS_MAIN(MaterialArchiveTest)
#include "test_material_archive.moc"
