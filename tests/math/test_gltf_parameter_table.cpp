// The glTF side of the parameter table (material/material_parameters.h): every row says where glTF
// keeps it, and the export, the import and the model loader follow the rows. A parameter with a
// glTF place survives export and import at a non-default value and lands where its row says; one
// without stays default; glTF's defaults are left out of the file.
#include "gltf/gltf_loader.h"
#include "gltf/gltf_material_factors.h"
#include "gltf/material_gltf.h"
#include "material/material_parameters.h"
#include "support/test_support.h"
#include "test_gltf_fixtures.h"

#include <QTest>

#include <set>
#include <sstream>

using namespace lookbench;
using nlohmann::json;

namespace {

// A value in `p`'s slider range that is neither `ours` nor glTF's default: a fraction `t` of the way.
float nonDefault(const MaterialParameter& p, float ours, double t)
{
    for (double s = t;; s += 0.1) {
        const float v = float(p.uiMin + (p.uiMax - p.uiMin) * s);
        if (v != ours && v != float(p.gltf.absent))
            return v;
    }
}

// `p` at a valid value that is neither our default nor glTF's.
void setNonDefault(Material& m, const MaterialParameter& p)
{
    const Material defaults;
    switch (p.kind) {
    case ParameterKind::Number: m.*p.number = nonDefault(p, defaults.*p.number, 0.37); break;
    case ParameterKind::Integer: m.*p.integer = int(nonDefault(p, float(defaults.*p.integer), 0.37)); break;
    case ParameterKind::Boolean: m.*p.boolean = !(defaults.*p.boolean); break;
    case ParameterKind::Colour:
        for (int c = 0; c < 3; ++c)
            (m.*p.colour)[c] = nonDefault(p, (defaults.*p.colour)[c], 0.37 + 0.2 * c);
        break;
    case ParameterKind::Vec2:
        for (int c = 0; c < 2; ++c)
            (m.*p.vec2)[c] = nonDefault(p, (defaults.*p.vec2)[c], 0.37 + 0.2 * c);
        break;
    }
}

void setToGltfDefault(Material& m, const MaterialParameter& p)
{
    if (p.kind == ParameterKind::Number)
        m.*p.number = float(p.gltf.absent);
    else if (p.kind == ParameterKind::Colour)
        m.*p.colour = glm::vec3(float(p.gltf.absent));
}

bool sameValue(const Material& a, const Material& b, const MaterialParameter& p)
{
    switch (p.kind) {
    case ParameterKind::Number: return a.*p.number == b.*p.number;
    case ParameterKind::Integer: return a.*p.integer == b.*p.integer;
    case ParameterKind::Boolean: return a.*p.boolean == b.*p.boolean;
    case ParameterKind::Colour: return a.*p.colour == b.*p.colour;
    case ParameterKind::Vec2: return a.*p.vec2 == b.*p.vec2;
    }
    return false;
}

// The value as the exported JSON should hold it.
json expectedJson(const Material& m, const MaterialParameter& p)
{
    switch (p.kind) {
    case ParameterKind::Number: return shortestDouble(m.*p.number);
    case ParameterKind::Integer: return m.*p.integer;
    case ParameterKind::Boolean: return m.*p.boolean;
    case ParameterKind::Colour: {
        const glm::vec3& c = m.*p.colour;
        json a = {shortestDouble(c.r), shortestDouble(c.g), shortestDouble(c.b)};
        if (p.gltf.conversion == GltfConversion::RgbOfRgba)
            a.push_back(1.0);
        return a;
    }
    case ParameterKind::Vec2: break;
    }
    return nullptr;
}

// Where the row says the value is in the exported material, or nullptr if it is not there.
const json* placeInFile(const json& material, const MaterialParameter& p)
{
    const json* at = &material;
    auto step = [&](const std::string& key) {
        at = at && at->is_object() && at->contains(key) ? &(*at)[key] : nullptr;
    };
    switch (p.gltf.place) {
    case GltfPlace::Core: {
        std::istringstream path(p.gltf.where);
        for (std::string part; std::getline(path, part, '.');)
            step(part);
        return at;
    }
    case GltfPlace::Extension: step("extensions"); step(p.gltf.where); step(p.gltf.key); return at;
    case GltfPlace::Extras: step("extras"); step("lookbench"); step(p.key); return at;
    case GltfPlace::None: break;
    }
    return nullptr;
}

bool lists(const json& file, const char* extension)
{
    const json used = file.value("extensionsUsed", json::array());
    return std::find(used.begin(), used.end(), extension) != used.end();
}

// glTF keeps occlusion strength and normal scale on those textures' infos: bind them so they travel.
void bindTexturesForTheirFactors(Material& m, const test::TempDir& dir)
{
    gltftest::writePng(dir.file("t.png"), 2, 2, std::vector<std::uint8_t>(16, 200));
    m.texture(TextureSlot::Orm).path = dir.file("t.png");
    m.texture(TextureSlot::Normal).path = dir.file("t.png");
}

} // namespace

class GltfParameterTableTest : public QObject {
    Q_OBJECT
private slots:
    // Each row names a place the mapping can reach, of a kind it can carry, and no two share one.
    // Rows with no glTF word are listed here on purpose: a new one must be added knowingly.
    void everyRowSaysWhereGltfKeepsIt()
    {
        // uvTiling, uvOffset: KHR_texture_transform, per texture. opacity, alphaCutoff: with alphaMode
        // (gltf_material_factors.h mapGltfAlpha), written only where the mode reads them.
        // iridescenceThickness: two members, iridescenceThicknessMinimum / Maximum (gltf_iridescence.h).
        const std::set<std::string> withoutGltf = {"uvTiling", "uvOffset", "opacity", "alphaCutoff",
                                                   "iridescenceThickness"};
        std::set<std::string> places;
        for (const MaterialParameter& p : materialParameters()) {
            const GltfMapping& g = p.gltf;
            const char* what = p.key;
            QCOMPARE(g.place == GltfPlace::None, withoutGltf.count(p.key) == 1);
            if (g.place == GltfPlace::Core || g.place == GltfPlace::Extension) {
                QVERIFY2(p.kind == ParameterKind::Number || p.kind == ParameterKind::Colour, what);
                QVERIFY2(g.absent >= p.min && g.absent <= p.max, what); // an absent value is a valid one
                QVERIFY2(g.conversion != GltfConversion::RgbOfRgba || p.kind == ParameterKind::Colour, what);
                QVERIFY2(g.conversion != GltfConversion::ZeroIsMax || p.kind == ParameterKind::Number, what);
                QVERIFY2(places.insert(std::string(g.where) + "/" + g.key).second, what);
            }
            switch (g.place) {
            case GltfPlace::Core:
                QVERIFY2(isGltfCoreProperty(g.where, p.kind), what);
                QVERIFY2(std::string(g.key).empty(), what);
                break;
            case GltfPlace::Extension:
                QVERIFY2(std::string(g.where).rfind("KHR_materials_", 0) == 0, what);
                QVERIFY2(!std::string(g.key).empty(), what);
                QVERIFY2(isGltfFactorExtension(g.where), what);
                break;
            case GltfPlace::Extras:
                QVERIFY2(p.kind == ParameterKind::Number || p.kind == ParameterKind::Integer ||
                             p.kind == ParameterKind::Boolean,
                         what);
                break;
            case GltfPlace::None: QVERIFY2(std::string(g.where).empty() && std::string(g.key).empty(), what); break;
            }
        }
    }

    // Every parameter with a glTF place at a non-default value: exported where its row says, and read
    // back by the import; the model loader reads the glTF ones and leaves our extras alone.
    void mappedParametersRoundTrip()
    {
        test::TempDir dir;
        MaterialDocument doc;
        Material& m = doc.material;
        for (const MaterialParameter& p : materialParameters())
            if (p.gltf.place != GltfPlace::None)
                setNonDefault(m, p);
        bindTexturesForTheirFactors(m, dir);
        const std::string gltf = dir.file("out/all.gltf");
        QCOMPARE(exportMaterialGltf(doc, gltf), std::string());

        const json file = json::parse(test::readFileBytes(gltf));
        const json& material = file["materials"][0];
        for (const MaterialParameter& p : materialParameters()) {
            if (p.gltf.place == GltfPlace::None)
                continue;
            const json* at = placeInFile(material, p);
            QVERIFY2(at, p.key);
            QVERIFY2(*at == expectedJson(m, p), (std::string(p.key) + ": " + at->dump()).c_str());
            if (p.gltf.place == GltfPlace::Extension)
                QVERIFY2(lists(file, p.gltf.where), p.gltf.where);
        }

        std::string error;
        const auto back = importGltfMaterial(gltf, 0, &error, dir.file("extracted"));
        QVERIFY2(back, error.c_str());
        const auto model = loadGltf(gltf, {}, &error);
        QVERIFY2(model, error.c_str());
        QVERIFY(model->warnings.empty());
        const Material defaults;
        for (const MaterialParameter& p : materialParameters()) {
            QVERIFY2(sameValue(back->material, m, p), p.key);
            const bool gltfWord = p.gltf.place == GltfPlace::Core || p.gltf.place == GltfPlace::Extension;
            QVERIFY2(sameValue(model->materials.at(0).material, gltfWord ? m : defaults, p), p.key);
        }
    }

    // Without textures to carry them, the parameters glTF has no word for come back at their defaults.
    void unmappedParametersStayDefault()
    {
        test::TempDir dir;
        MaterialDocument doc;
        for (const MaterialParameter& p : materialParameters())
            if (p.gltf.place == GltfPlace::None)
                setNonDefault(doc.material, p);
        const std::string gltf = dir.file("none.gltf");
        QCOMPARE(exportMaterialGltf(doc, gltf), std::string());
        std::string error;
        const auto back = importGltfMaterial(gltf, 0, &error, dir.file("extracted"));
        QVERIFY2(back, error.c_str());
        const Material defaults;
        // Except iridescenceThickness, which travels in two members of its own (gltf/gltf_iridescence.h).
        for (const MaterialParameter& p : materialParameters())
            QVERIFY2(sameValue(back->material, std::string_view(p.key) == "iridescenceThickness" ? doc.material : defaults, p),
                     p.key);
    }

    // glTF's defaults are left out of the file, and so are the extensions holding nothing else; the
    // import reads the absence as those defaults.
    void gltfDefaultsAreLeftOut()
    {
        test::TempDir dir;
        MaterialDocument doc;
        for (const MaterialParameter& p : materialParameters())
            if (p.gltf.place == GltfPlace::Core || p.gltf.place == GltfPlace::Extension)
                setToGltfDefault(doc.material, p);
        bindTexturesForTheirFactors(doc.material, dir);
        const std::string gltf = dir.file("defaults.gltf");
        QCOMPARE(exportMaterialGltf(doc, gltf), std::string());
        const json file = json::parse(test::readFileBytes(gltf));
        const json& material = file["materials"][0];
        QVERIFY2(!material.contains("extensions"), material.dump().c_str());
        std::string error;
        const auto back = importGltfMaterial(gltf, 0, &error, dir.file("extracted"));
        QVERIFY2(back, error.c_str());
        for (const MaterialParameter& p : materialParameters()) {
            if (p.gltf.place != GltfPlace::Core && p.gltf.place != GltfPlace::Extension)
                continue;
            QVERIFY2(!placeInFile(material, p), p.key);
            if (p.gltf.place == GltfPlace::Extension)
                QVERIFY2(!lists(file, p.gltf.where), p.gltf.where);
            QVERIFY2(sameValue(back->material, doc.material, p), p.key);
        }
    }

    // An empty glTF material is glTF's defaults (the specification's, written out here), which are
    // the rows' absent values.
    void emptyMaterialIsGltfDefaults()
    {
        test::TempDir dir;
        gltftest::Builder b = gltftest::quadModel();
        b.add("materials", json::object());
        b.doc["meshes"][0]["primitives"][0]["material"] = 0;
        std::string error;
        const auto model = loadGltf(b.write(dir.path(), "empty"), {}, &error);
        QVERIFY2(model, error.c_str());
        const Material& m = model->materials.at(0).material;
        QCOMPARE(m.baseColor, glm::vec3(1.0f));
        QCOMPARE(m.metallic, 1.0f);
        QCOMPARE(m.roughness, 1.0f);
        QCOMPARE(m.aoStrength, 1.0f);
        QCOMPARE(m.normalStrength, 1.0f);
        QCOMPARE(m.emissiveColor, glm::vec3(0.0f));
        QCOMPARE(m.emissiveStrength, 1.0f);
        QCOMPARE(m.ior, 1.5f);
        QCOMPARE(m.transmission, 0.0f);
        for (const MaterialParameter& p : materialParameters()) {
            if (p.gltf.place != GltfPlace::Core && p.gltf.place != GltfPlace::Extension)
                continue;
            Material absent;
            setToGltfDefault(absent, p);
            QVERIFY2(sameValue(m, absent, p), p.key);
        }
    }

    // Out-of-range values are clamped with a note naming the glTF property; IOR 0 (infinite) is the
    // highest IOR our material holds, without a note.
    void outOfRangeIsClampedAndNamed()
    {
        test::TempDir dir;
        gltftest::Builder b = gltftest::quadModel();
        gltftest::writePng(dir.file("n.png"), 2, 2, std::vector<std::uint8_t>(16, 128));
        b.add("images", {{"uri", "n.png"}});
        b.add("textures", {{"source", 0}});
        b.add("materials", json::parse(R"({"name": "Far",
            "pbrMetallicRoughness": {"baseColorFactor": [2, 0.5, -1, 1], "metallicFactor": 1.5, "roughnessFactor": -0.5},
            "occlusionTexture": {"index": 0, "strength": 3}, "normalTexture": {"index": 0, "scale": 9},
            "emissiveFactor": [0, 4, 0],
            "extensions": {"KHR_materials_emissive_strength": {"emissiveStrength": 2000},
                           "KHR_materials_ior": {"ior": 0}, "KHR_materials_transmission": {"transmissionFactor": -1}}})"));
        b.doc["meshes"][0]["primitives"][0]["material"] = 0;
        b.doc["extensionsUsed"] = {"KHR_materials_emissive_strength", "KHR_materials_ior", "KHR_materials_transmission"};
        std::string error;
        const auto model = loadGltf(b.write(dir.path(), "far"), {}, &error);
        QVERIFY2(model, error.c_str());
        const std::string w = "material 0 ('Far'): ";
        QCOMPARE(model->warnings, (std::vector<std::string>{
                                      w + "baseColorFactor 2 is outside [0, 1]; 1 used",
                                      w + "baseColorFactor -1 is outside [0, 1]; 0 used",
                                      w + "metallicFactor 1.5 is outside [0, 1]; 1 used",
                                      w + "roughnessFactor -0.5 is outside [0, 1]; 0 used",
                                      w + "occlusionTexture.strength 3 is outside [0, 1]; 1 used",
                                      w + "normalTexture.scale 9 is outside [0, 8]; 8 used",
                                      w + "emissiveFactor 4 is outside [0, 1]; 1 used",
                                      w + "emissiveStrength 2000 is outside [0, 1000]; 1000 used",
                                      w + "transmissionFactor -1 is outside [0, 1]; 0 used"}));
        const Material& m = model->materials.at(0).material;
        QCOMPARE(m.baseColor, glm::vec3(1.0f, 0.5f, 0.0f));
        QCOMPARE(m.ior, 4.0f);
        QCOMPARE(m.transmission, 0.0f);
    }
};

QTEST_GUILESS_MAIN(GltfParameterTableTest)
#include "test_gltf_parameter_table.moc"
