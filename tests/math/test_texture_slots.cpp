// The texture slots of issue 21 on the CPU: the lobes' factor textures and the separate roughness /
// metallic / occlusion maps in the material JSON (names, channels, round trip, refusals), the ORM
// packing of the separate maps (channel choice, resampling of other sizes, missing files), and the
// glTF material export / import of the lobe textures under glTF's names.
#include "gltf/material_gltf.h"
#include "material/material_json.h"
#include "material/orm_packing.h"
#include "material/texture_channels.h"
#include "support/test_support.h"

#include <OpenImageIO/typedesc.h>
#include <QTest>

using namespace lookbench;
using nlohmann::json;

namespace {

// A w x h RGBA8 PNG whose texel (x, y) is f(x, y) (four values in 0..1).
template <typename F>
std::string writeRgba(const test::TempDir& dir, const std::string& name, int w, int h, F f)
{
    std::vector<float> px(size_t(w) * size_t(h) * 4);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int c = 0; c < 4; ++c)
                px[(size_t(y) * size_t(w) + size_t(x)) * 4 + size_t(c)] = f(x, y)[c];
    const std::string path = dir.file(name);
    if (!test::writeImageFile(path, w, h, 4, OIIO::TypeDesc::UINT8, px))
        qFatal("cannot write %s", path.c_str());
    return path;
}

float ramp(int x, int y) { return float((x * 7 + y * 13) % 256) / 255.0f; }

} // namespace

class TextureSlotsTest : public QObject {
    Q_OBJECT
private slots:
    void newSlotsRoundTripThroughJson()
    {
        test::TempDir dir;
        const std::string text = R"({"schemaVersion": 2, "clearcoat": 1, "sheenColor": [1, 1, 1],
          "textures": {
            "clearcoat": {"path": "t/cc.png"}, "clearcoatRoughness": {"path": "t/ccr.png"},
            "sheenColor": {"path": "t/sc.png"}, "sheenRoughness": {"path": "t/sr.png"},
            "specular": {"path": "t/s.png"}, "specularColor": {"path": "t/scol.png", "colorSpace": "linear"},
            "roughness": {"path": "t/rough.png", "channel": "a"}, "metallic": {"path": "t/metal.png"},
            "occlusion": {"path": "t/ao.png", "channel": "G"}}})";
        test::writeTextFile(dir.file("m.json"), text);
        std::string error;
        const auto doc = loadMaterial(dir.file("m.json"), &error);
        QVERIFY2(doc, error.c_str());
        const Material& m = doc->material;
        QVERIFY2(doc->unknownFields.empty(), doc->unknownFields.dump().c_str());
        QCOMPARE(m.texture(TextureSlot::SheenColor).colorSpace, TextureColorSpace::Srgb); // colour slot default
        QCOMPARE(m.texture(TextureSlot::SpecularColor).colorSpace, TextureColorSpace::Linear);
        QCOMPARE(m.texture(TextureSlot::Specular).colorSpace, TextureColorSpace::Raw);
        QCOMPARE(m.texture(TextureSlot::Roughness).channel, TextureChannel::A);
        QCOMPARE(m.texture(TextureSlot::Metallic).channel, TextureChannel::B); // the slot's default
        QCOMPARE(m.texture(TextureSlot::Occlusion).channel, TextureChannel::G);
        QCOMPARE(fs_name(m.texture(TextureSlot::ClearcoatRoughness).path), std::string("ccr.png"));
        QCOMPARE(saveMaterial(*doc, dir.file("b.json")), std::string());
        const json saved = json::parse(test::readFileBytes(dir.file("b.json")));
        QVERIFY2(saved["textures"]["roughness"]["channel"] == json("a"), saved.dump().c_str());
        QVERIFY2(saved["textures"]["occlusion"]["channel"] == json("g"), saved.dump().c_str());
        QVERIFY2(saved["textures"]["specular"]["path"] == json("t/s.png"), saved.dump().c_str());
        QVERIFY2(!saved["textures"]["specular"].contains("channel"), saved.dump().c_str()); // glTF fixes it
        const auto back = loadMaterial(dir.file("b.json"), &error);
        QVERIFY2(back, error.c_str());
        QVERIFY(back->material == m);
    }

    void badChannelIsRefusedByName()
    {
        std::string error;
        QVERIFY(!parseMaterial(R"({"schemaVersion": 2, "textures": {"roughness": {"path": "r.png", "channel": "x"}}})",
                               "/tmp/m.json", &error));
        QVERIFY2(error.find("textures.roughness.channel") != std::string::npos, error.c_str());
        QVERIFY2(error.find("expected r, g, b or a") != std::string::npos, error.c_str());
        // On a slot whose channel glTF fixes, "channel" is not ours: kept as an unknown field.
        const auto doc = parseMaterial(R"({"schemaVersion": 2, "textures": {"specular": {"path": "s.png", "channel": "r"}}})",
                                       "/tmp/m.json", &error);
        QVERIFY2(doc, error.c_str());
        QVERIFY2(doc->unknownFields["textures"]["specular"]["channel"] == json("r"), doc->unknownFields.dump().c_str());
    }

    // Roughness in channel A of an RGBA file packs to the same values as the same data in an ORM's G.
    void channelAPacksLikeOrmGreen()
    {
        test::TempDir dir;
        constexpr int n = 16;
        const std::string orm = writeRgba(dir, "orm.png", n, n, [](int x, int y) {
            return glm::vec4(0.25f, ramp(x, y), 0.75f, 1.0f);
        });
        const std::string alpha = writeRgba(dir, "rough_a.png", n, n, [](int x, int y) {
            return glm::vec4(0.9f, 0.1f, 0.5f, ramp(x, y)); // R, G, B are decoys
        });
        OrmInputs packedOrm;
        packedOrm.orm = TextureRef{orm, TextureColorSpace::Raw, {}};
        packedOrm.metallic = TextureRef{orm, TextureColorSpace::Raw, {}, TextureChannel::B}; // forces packing
        OrmInputs separate = packedOrm;
        separate.roughness = TextureRef{alpha, TextureColorSpace::Raw, {}, TextureChannel::A};
        const PackedOrm a = packOrm(packedOrm, 4096), b = packOrm(separate, 4096);
        QVERIFY(a.errors.empty() && b.errors.empty());
        QCOMPARE(a.width, n);
        QCOMPARE(b.width, n);
        float worst = 0.0f;
        for (size_t i = 0; i < a.rgba.size(); ++i)
            worst = std::max(worst, std::abs(a.rgba[i] - b.rgba[i]));
        QCOMPARE(worst, 0.0f); // the same 8-bit codes, unresampled
        // The separate map won for G only: R and B are the ORM's.
        QVERIFY(test::near(b.rgba[0], 0.25f, 1.0f / 255.0f) && test::near(b.rgba[2], 0.75f, 1.0f / 255.0f));
        QVERIFY(separate.key() != packedOrm.key());
    }

    // Inputs of different sizes are resampled to the largest width and height, bilinearly at texel
    // centres, and the resampling is reported; a channel with no input is 1.
    void otherSizesAreResampled()
    {
        test::TempDir dir;
        const std::string big = writeRgba(dir, "ao.png", 8, 4, [](int, int) { return glm::vec4(0.5f); });
        // 2 x 2: left column 0, right column 1.
        const std::string small = writeRgba(dir, "m.png", 2, 2, [](int x, int) { return glm::vec4(float(x)); });
        OrmInputs in;
        in.occlusion = TextureRef{big, TextureColorSpace::Raw, {}, TextureChannel::R};
        in.metallic = TextureRef{small, TextureColorSpace::Raw, {}, TextureChannel::R};
        const PackedOrm p = packOrm(in, 4096);
        QVERIFY(p.errors.empty());
        QCOMPARE(p.width, 8);
        QCOMPARE(p.height, 4);
        bool noted = false;
        for (const std::string& note : p.notes)
            noted = noted || note.find("m.png: 2x2 resampled to 8x4") != std::string::npos;
        QVERIFY(noted);
        auto at = [&](int x, int c) { return p.rgba[size_t(x) * 4 + size_t(c)]; };
        // Texel x of 8 maps to (x + 0.5) / 4 - 0.5 of the 2-texel row: clamped 0 for x <= 1, 1 for x >= 6.
        QCOMPARE(at(0, 2), 0.0f);
        QCOMPARE(at(7, 2), 1.0f);
        QVERIFY(test::near(at(3, 2), 0.375f, 1e-6f)); // (3.5 / 4 - 0.5) = 0.375
        QVERIFY(test::near(at(3, 0), 0.5f, 1.0f / 255.0f));
        QCOMPARE(at(3, 1), 1.0f); // no roughness input, no ORM: 1, the factor alone
    }

    void missingFileIsNamed()
    {
        test::TempDir dir;
        const std::string orm = writeRgba(dir, "orm.png", 4, 4, [](int, int) { return glm::vec4(0.5f); });
        OrmInputs in;
        in.orm = TextureRef{orm, TextureColorSpace::Raw, {}};
        in.roughness = TextureRef{dir.file("gone.png"), TextureColorSpace::Raw, {}, TextureChannel::G};
        const PackedOrm p = packOrm(in, 4096);
        QCOMPARE(p.errors.size(), size_t(1));
        QVERIFY2(p.errors[0].rfind(dir.file("gone.png") + ": ", 0) == 0, p.errors[0].c_str());
        // The rest still packs: G falls back to the ORM map's.
        QCOMPARE(p.width, 4);
        QVERIFY(test::near(p.rgba[1], 0.5f, 1.0f / 255.0f));
        // The document names the missing file by slot, as for every slot.
        Material m;
        m.texture(TextureSlot::Roughness).path = dir.file("gone.png");
        const auto missing = findMissingTextures(m);
        QCOMPARE(missing.size(), size_t(1));
        QVERIFY2(describeMissingTexture(missing[0]).rfind("textures.roughness: " + dir.file("gone.png"), 0) == 0,
                 describeMissingTexture(missing[0]).c_str());
    }

    // Each lobe texture is written under glTF's name in its extension and read back into its slot; the
    // separate maps travel packed as the ORM image (glTF has no slot for them).
    void gltfMaterialRoundTrip()
    {
        test::TempDir dir;
        const std::string tex = writeRgba(dir, "t.png", 4, 4, [](int x, int y) { return glm::vec4(ramp(x, y)); });
        const std::string rough = writeRgba(dir, "r.png", 4, 4, [](int, int) { return glm::vec4(0, 0, 0, 0.25f); });
        MaterialDocument doc;
        Material& m = doc.material;
        m.clearcoat = 0.5f;
        m.sheenColor = glm::vec3(1.0f);
        m.specular = 0.5f;
        for (TextureSlot s : {TextureSlot::Clearcoat, TextureSlot::ClearcoatRoughness, TextureSlot::SheenColor,
                              TextureSlot::SheenRoughness, TextureSlot::Specular, TextureSlot::SpecularColor})
            m.texture(s).path = tex;
        m.texture(TextureSlot::Roughness) = TextureRef{rough, TextureColorSpace::Raw, {}, TextureChannel::A};
        m.uvTiling = glm::vec2(2.0f);
        for (const char* ext : {".gltf", ".glb"}) {
            const std::string out = dir.file(std::string("m") + ext);
            const std::string error = ext == std::string(".gltf") ? exportMaterialGltf(doc, out) : exportMaterialGlb(doc, out);
            QVERIFY2(error.empty(), error.c_str());
            if (ext == std::string(".gltf")) {
                const json file = json::parse(test::readFileBytes(out));
                const json& x = file["materials"][0]["extensions"];
                for (const auto& [e, key] : {std::pair{"KHR_materials_clearcoat", "clearcoatTexture"},
                                             {"KHR_materials_clearcoat", "clearcoatRoughnessTexture"},
                                             {"KHR_materials_sheen", "sheenColorTexture"},
                                             {"KHR_materials_sheen", "sheenRoughnessTexture"},
                                             {"KHR_materials_specular", "specularTexture"},
                                             {"KHR_materials_specular", "specularColorTexture"}}) {
                    QVERIFY2(x[e][key]["index"].is_number_integer(), key);
                    QVERIFY2(x[e][key]["extensions"]["KHR_texture_transform"]["scale"][0] == json(2.0), key);
                }
                QVERIFY(file["materials"][0]["pbrMetallicRoughness"]["metallicRoughnessTexture"]["index"].is_number());
            }
            std::string importError;
            const auto back = importGltfMaterial(out, 0, &importError, dir.file(std::string("x") + ext));
            QVERIFY2(back, importError.c_str());
            for (TextureSlot s : {TextureSlot::Clearcoat, TextureSlot::ClearcoatRoughness, TextureSlot::SheenColor,
                                  TextureSlot::SheenRoughness, TextureSlot::Specular, TextureSlot::SpecularColor})
                QVERIFY2(!back->material.texture(s).empty(), textureSlotName(s));
            QCOMPARE(back->material.clearcoat, 0.5f);
            QCOMPARE(back->material.uvTiling, glm::vec2(2.0f));
            // The packed ORM image carries the roughness map's alpha in G.
            const std::string orm = back->material.texture(TextureSlot::Orm).path;
            QVERIFY2(!orm.empty(), ext);
            const test::ImageFile<float> img = test::readImageFloat(orm);
            QVERIFY2(img.width == 4 && img.channels >= 3, orm.c_str());
            QVERIFY2(test::near(img.at(1, 1, 1), 0.25f, 1.0f / 255.0f), qPrintable(QString::number(img.at(1, 1, 1))));
            QVERIFY(back->material.texture(TextureSlot::Roughness).empty());
        }
    }

private:
    static std::string fs_name(const std::string& path) { return path.substr(path.find_last_of('/') + 1); }
};

QTEST_GUILESS_MAIN(TextureSlotsTest)
#include "test_texture_slots.moc"
