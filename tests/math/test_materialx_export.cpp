// The MaterialX side of the parameter table (material/material_parameters.h) and the document
// material/materialx_export.h writes: every row says where MaterialX keeps it, surface rows name real
// open_pbr_surface inputs of the type their kind gives, and a row set off its default shows up exactly
// where it says (a surface input, the normalmap node, the texcoord transform, or a noted attribute).
// Whether MaterialX itself accepts the documents is cli_test_exchange_validators' job (node).
#include "material/material_parameters.h"
#include "material/materialx_export.h"

#include "support/test_support.h"

#include <QTest>

#include <cmath>
#include <limits>

#include <map>

using namespace lookbench;

namespace {

// open_pbr_surface's inputs in MaterialX 1.39's standard library (libraries/bxdf/open_pbr_surface.mtlx).
const std::map<std::string, std::string> kOpenPbrInputs = {
    {"base_weight", "float"},
    {"base_color", "color3"},
    {"base_diffuse_roughness", "float"},
    {"base_metalness", "float"},
    {"specular_weight", "float"},
    {"specular_color", "color3"},
    {"specular_roughness", "float"},
    {"specular_ior", "float"},
    {"specular_roughness_anisotropy", "float"},
    {"transmission_weight", "float"},
    {"transmission_color", "color3"},
    {"transmission_depth", "float"},
    {"subsurface_weight", "float"},
    {"subsurface_color", "color3"},
    {"fuzz_weight", "float"},
    {"fuzz_color", "color3"},
    {"fuzz_roughness", "float"},
    {"coat_weight", "float"},
    {"coat_color", "color3"},
    {"coat_roughness", "float"},
    {"coat_ior", "float"},
    {"coat_darkening", "float"},
    {"thin_film_weight", "float"},
    {"thin_film_thickness", "float"},
    {"thin_film_ior", "float"},
    {"emission_luminance", "float"},
    {"emission_color", "color3"},
    {"geometry_opacity", "float"},
    {"geometry_thin_walled", "boolean"},
    {"geometry_normal", "vector3"},
};

std::string documentOf(const Material& m, std::vector<std::string>* notes = nullptr,
                       std::array<std::string, kTextureSlotCount> files = {})
{
    std::vector<std::string> ignored;
    return materialXDocument(m, files, notes ? notes : &ignored);
}

// The text of the first element <category ...> ... </category> in `doc`.
std::string element(const std::string& doc, const std::string& category)
{
    const size_t begin = doc.find("<" + category + " ");
    const size_t end = doc.find("</" + category + ">", begin);
    return begin == std::string::npos || end == std::string::npos ? std::string() : doc.substr(begin, end - begin);
}

bool contains(const std::string& text, const std::string& piece)
{
    return text.find(piece) != std::string::npos;
}

} // namespace

class MaterialXExportTest : public QObject {
    Q_OBJECT
  private slots:
    void everyRowSaysWhereMaterialXKeepsIt()
    {
        for (const MaterialParameter& p : materialParameters()) {
            QVERIFY2(p.mtlx.place != MaterialXPlace::Unset, p.key);
            if (p.mtlx.place != MaterialXPlace::Surface)
                continue;
            const auto it = kOpenPbrInputs.find(p.mtlx.input);
            QVERIFY2(it != kOpenPbrInputs.end(), p.mtlx.input);
            const char* type = p.kind == ParameterKind::Colour ? "color3" : "float";
            QVERIFY2(it->second == type, p.key);
        }
    }

    void aRowOffItsDefaultLandsWhereItSays()
    {
        for (const MaterialParameter& p : materialParameters()) {
            Material m;
            m.texture(TextureSlot::Normal).path = "/textures/n.png";
            std::array<std::string, kTextureSlotCount> files{};
            files[size_t(TextureSlot::Normal)] = "m_normal.png";
            std::string value;
            switch (p.kind) {
            case ParameterKind::Number:
                m.*p.number = float(p.uiMin + 0.37 * (p.uiMax - p.uiMin));
                value = nlohmann::json(shortestDouble(m.*p.number)).dump();
                break;
            case ParameterKind::Integer:
                m.*p.integer = int(p.min) + 3;
                value = std::to_string(m.*p.integer);
                break;
            case ParameterKind::Boolean:
                m.*p.boolean = !(m.*p.boolean);
                value = m.*p.boolean ? "true" : "false";
                break;
            case ParameterKind::Colour:
                m.*p.colour = glm::vec3(0.25f, 0.5f, 0.125f);
                value = "0.25, 0.5, 0.125";
                break;
            case ParameterKind::Vec2:
                m.*p.vec2 = glm::vec2(3.0f, 0.25f);
                value = "3.0, 0.25";
                break;
            }
            std::vector<std::string> notes;
            const std::string doc = documentOf(m, &notes, files);
            const std::string type = p.kind == ParameterKind::Colour ? "color3" : "float";
            switch (p.mtlx.place) {
            case MaterialXPlace::Surface:
                QVERIFY2(contains(element(doc, "open_pbr_surface"), std::string("<input name=\"") + p.mtlx.input +
                                                                        "\" type=\"" + type + "\" value=\"" + value),
                         (p.key + std::string(": ") + doc).c_str());
                break;
            case MaterialXPlace::NodeInput:
                QVERIFY2(contains(element(doc, p.mtlx.node), std::string("<input name=\"") + p.mtlx.input +
                                                                 "\" type=\"" + type + "\" value=\"" + value),
                         (p.key + std::string(": ") + doc).c_str());
                break;
            case MaterialXPlace::UvTransform:
                QVERIFY2(contains(doc, "type=\"vector2\" value=\"" + value + "\""),
                         (p.key + std::string(": ") + doc).c_str());
                QVERIFY(contains(element(doc, "image"), "nodename=\"N_uv_transformed\""));
                break;
            case MaterialXPlace::Attribute: {
                QVERIFY2(
                    contains(element(doc, "surfacematerial"), std::string("lookbench_") + p.key + "=\"" + value + "\""),
                    (p.key + std::string(": ") + doc).c_str());
                bool noted = false;
                for (const std::string& n : notes)
                    noted = noted || n.rfind(std::string(p.key) + " = " + value, 0) == 0;
                QVERIFY2(noted, p.key);
                break;
            }
            case MaterialXPlace::Custom:
                break; // their own mapping: opacityFollowsTheAlphaMode, volumeMapsToTransmissionDepth
            case MaterialXPlace::Anisotropy:
                break; // converted, not copied: anisotropyFollowsOpenPbr()
            case MaterialXPlace::Unset:
                QFAIL(p.key);
            }
        }
    }

    // geometry_opacity is the opacity where the alpha mode reads it (blend, mask; the mode kept as an
    // attribute), and absent (OpenPBR's 1) for an opaque material.
    void opacityFollowsTheAlphaMode()
    {
        Material m;
        m.opacity = 0.25f;
        QVERIFY(!contains(documentOf(m), "geometry_opacity"));
        for (AlphaMode mode : {AlphaMode::Blend, AlphaMode::Mask}) {
            m.alphaMode = mode;
            const std::string doc = documentOf(m);
            QVERIFY2(contains(element(doc, "open_pbr_surface"), R"(<input name="geometry_opacity" type="float" value="0.25")"),
                     doc.c_str());
            QVERIFY2(contains(element(doc, "surfacematerial"),
                              std::string("lookbench_alphaMode=\"") + (mode == AlphaMode::Blend ? "blend" : "mask") + "\""),
                     doc.c_str());
        }
    }

    // An absorbing volume is OpenPBR's transmission depth and colour (the colour white light takes at
    // that depth, as glTF's attenuation colour at its distance); without absorption the transmission
    // colour stays the base colour.
    void volumeMapsToTransmissionDepth()
    {
        Material m;
        m.baseColor = glm::vec3(0.5f);
        m.transmission = 1.0f;
        m.thickness = 0.5f;
        m.attenuationColor = glm::vec3(0.25f, 0.5f, 0.125f);
        m.attenuationDistance = 2.0f;
        std::string doc = documentOf(m);
        const std::string surface = element(doc, "open_pbr_surface");
        QVERIFY2(contains(surface, R"(<input name="transmission_color" type="color3" value="0.25, 0.5, 0.125")"), doc.c_str());
        QVERIFY2(contains(surface, R"(<input name="transmission_depth" type="float" value="2.0")"), doc.c_str());
        QCOMPARE(surface.find("transmission_color"), surface.rfind("transmission_color")); // once
        m.attenuationDistance = std::numeric_limits<float>::infinity();
        doc = documentOf(m);
        QVERIFY2(contains(element(doc, "open_pbr_surface"), R"(<input name="transmission_color" type="color3" value="0.5, 0.5, 0.5")"),
                 doc.c_str());
        QVERIFY(!contains(doc, "transmission_depth"));
        QVERIFY(!contains(doc, "inf"));
    }

    // glTF's sheen is OpenPBR's fuzz: colour and roughness as they are, weight 1 exactly when the
    // colour is not black (glTF's "no sheen"), and no lookbench_sheen* attribute left.
    void sheenIsOpenPbrFuzz()
    {
        Material m;
        std::string doc = documentOf(m);
        QVERIFY(!contains(doc, "fuzz_weight") && !contains(doc, "lookbench_sheen"));
        m.sheenColor = glm::vec3(0.5f, 0.25f, 1.0f);
        m.sheenRoughness = 0.75f;
        doc = documentOf(m);
        const std::string surface = element(doc, "open_pbr_surface");
        QVERIFY2(contains(surface, R"(<input name="fuzz_weight" type="float" value="1.0")"), doc.c_str());
        QVERIFY2(contains(surface, R"(<input name="fuzz_color" type="color3" value="0.5, 0.25, 1.0")"), doc.c_str());
        QVERIFY2(contains(surface, R"(<input name="fuzz_roughness" type="float" value="0.75")"), doc.c_str());
        QVERIFY(!contains(doc, "lookbench_sheen"));
    }

    // glTF's (roughness, strength) become OpenPBR's (specular_roughness, specular_roughness_anisotropy)
    // with the same two alphas, and the rotation turns geometry_tangent about the normal.
    void anisotropyFollowsOpenPbr()
    {
        Material m;
        m.roughness = 0.4f;
        QVERIFY(!contains(documentOf(m), "specular_roughness_anisotropy"));
        m.anisotropyRotation = 0.5f;
        QVERIFY2(!contains(documentOf(m), "rotate3d"), "no anisotropy: the rotation means nothing");
        m.anisotropy = 0.5f;
        const std::string doc = documentOf(m);
        const double alpha = 0.16, alphaT = alpha + (1.0 - alpha) * 0.25; // mix(alpha, 1, 0.5^2)
        const double a = 1.0 - alpha / alphaT;
        // OpenPBR's alpha_t = r^2 sqrt(2 / (1 + (1 - a)^2)) must give glTF's alpha_t back.
        const double r = std::sqrt(alphaT / std::sqrt(2.0 / (1.0 + (1.0 - a) * (1.0 - a))));
        const std::string surface = element(doc, "open_pbr_surface");
        const auto number = [&](const std::string& input) {
            const std::string key = "<input name=\"" + input + "\" type=\"float\" value=\"";
            const size_t at = surface.find(key);
            return at == std::string::npos ? -1.0 : std::stod(surface.substr(at + key.size()));
        };
        QVERIFY2(std::abs(number("specular_roughness_anisotropy") - a) < 1e-6, surface.c_str());
        QVERIFY2(std::abs(number("specular_roughness") - r) < 1e-6, surface.c_str());
        QVERIFY(contains(surface, "<input name=\"geometry_tangent\" type=\"vector3\" nodename=\"N_anisotropy_tangent\""));
        QVERIFY(contains(element(doc, "rotate3d"), "<input name=\"amount\" type=\"float\" value=\"28.6478"));
    }

    // KHR_materials_iridescence onto OpenPBR's thin film (docs/lobe-iridescence.md): the factor is
    // thin_film_weight, the IOR thin_film_ior, the thickness (nm) thin_film_thickness in micrometres: the
    // maximum without a map, mix(minimum, maximum, the map's G) with one; the factor map multiplies the weight.
    void iridescenceIsOpenPbrThinFilm()
    {
        Material m;
        m.iridescenceThickness = glm::vec2(150.0f, 650.0f);
        QVERIFY2(!contains(documentOf(m), "thin_film_thickness"), "no film: no thickness");
        m.iridescence = 0.8f;
        m.iridescenceIor = 1.6f;
        const std::string surface = element(documentOf(m), "open_pbr_surface");
        QVERIFY2(contains(surface, "<input name=\"thin_film_weight\" type=\"float\" value=\"0.8\""), surface.c_str());
        QVERIFY(contains(surface, "<input name=\"thin_film_ior\" type=\"float\" value=\"1.6\""));
        QVERIFY2(contains(surface, "<input name=\"thin_film_thickness\" type=\"float\" value=\"0.65\""), surface.c_str());
        std::array<std::string, kTextureSlotCount> files{};
        m.texture(TextureSlot::IridescenceThickness).path = "/t/thick.png";
        m.texture(TextureSlot::Iridescence).path = "/t/film.png";
        files[size_t(TextureSlot::IridescenceThickness)] = "m_thick.png";
        files[size_t(TextureSlot::Iridescence)] = "m_film.png";
        const std::string mapped = documentOf(m, nullptr, files);
        const std::string mix = element(mapped, "mix");
        QVERIFY2(contains(element(mapped, "open_pbr_surface"),
                          "<input name=\"thin_film_thickness\" type=\"float\" nodename=\"N_thin_film_thickness\""),
                 mapped.c_str());
        QVERIFY(contains(mix, "<input name=\"bg\" type=\"float\" value=\"0.15\""));
        QVERIFY(contains(mix, "<input name=\"fg\" type=\"float\" value=\"0.65\""));
        QVERIFY(contains(mapped, "m_thick.png") && contains(mapped, "m_film.png"));
        QVERIFY(contains(element(mapped, "open_pbr_surface"), "<input name=\"thin_film_weight\" type=\"float\" nodename="));
    }

    void texturesAreWiredWithTheirColourSpaces()
    {
        Material m;
        m.baseColor = glm::vec3(0.5f);
        const std::pair<TextureSlot, const char*> maps[] = {{TextureSlot::BaseColor, "a.png"},
                                                            {TextureSlot::Orm, "b.png"},
                                                            {TextureSlot::Normal, "c.png"},
                                                            {TextureSlot::Emissive, "d.exr"},
                                                            {TextureSlot::Height, "e.png"}};
        std::array<std::string, kTextureSlotCount> files{};
        for (const auto& [slot, name] : maps) {
            m.texture(slot).path = std::string("/t/") + name;
            files[size_t(slot)] = name;
        }
        m.texture(TextureSlot::Emissive).colorSpace = TextureColorSpace::Linear;
        std::vector<std::string> notes;
        const std::string doc = documentOf(m, &notes, files);
        for (const char* piece :
             {R"(value="a.png" colorspace="srgb_texture")", R"(value="b.png" colorspace="raw")",
              R"(value="c.png" colorspace="raw")", R"(value="d.exr" colorspace="lin_rec709")",
              R"(<image name="N_baseColor_image" type="color3">)", R"(<image name="N_orm_image" type="vector3">)",
              R"(<extract name="N_orm_roughness" type="float">)", R"(<extract name="N_orm_metalness" type="float">)",
              R"(<input name="base_color" type="color3" nodename="N_base_color" />)",
              R"(<input name="specular_roughness" type="float" nodename="N_specular_roughness" />)",
              R"(<input name="base_metalness" type="float" nodename="N_base_metalness" />)",
              R"(<input name="emission_color" type="color3" nodename="N_emission_color" />)",
              R"(<input name="geometry_normal" type="vector3" nodename="N_normal_map" />)",
              R"(lookbench_heightTexture="e.png")"})
            QVERIFY2(contains(doc, piece), piece);
        // The factor multiplies the map, as the renderer does.
        QVERIFY(contains(element(doc, "multiply"), R"(<input name="in2" type="color3" value="0.5, 0.5, 0.5" />)"));
        // No uv transform when tiling and offset are the identity: images read uv0 as is.
        QVERIFY(!contains(doc, "texcoord"));
        // An OpenGL normal map goes straight into normalmap; no green flip.
        QVERIFY(!contains(doc, "N_normal_opengl"));
        QVERIFY(!contains(doc, "coat_ior")); // no coat
    }

    // The coat's own normal map goes into geometry_coat_normal (flipped like the base's for DirectX),
    // and the coat keeps glTF's IOR 1.5 rather than OpenPBR's default 1.6.
    void coatNormalAndIorAreWired()
    {
        Material m;
        m.clearcoat = 0.8f;
        m.normalConvention = NormalConvention::DirectX;
        m.texture(TextureSlot::ClearcoatNormal).path = "/t/coat.png";
        std::array<std::string, kTextureSlotCount> files{};
        files[size_t(TextureSlot::ClearcoatNormal)] = "coat.png";
        std::vector<std::string> notes;
        const std::string doc = documentOf(m, &notes, files);
        for (const char* piece : {R"(value="coat.png" colorspace="raw")", R"(<normalmap name="N_coat_normal_map")",
                                  R"(<input name="geometry_coat_normal" type="vector3" nodename="N_coat_normal_map" />)",
                                  R"(<input name="coat_ior" type="float" value="1.5" />)", "N_coat_normal_opengl"})
            QVERIFY2(contains(doc, piece), piece);
        QVERIFY(!contains(doc, R"(name="geometry_normal")"));
        m.clearcoat = 0.0f; // without a coat its map is not wired
        QVERIFY(!contains(documentOf(m, &notes, files), "geometry_coat_normal"));
    }

    void namesAndTextAreValidXml()
    {
        QCOMPARE(materialXName("Polished gold (copy)"), std::string("Polished_gold__copy_"));
        QCOMPARE(materialXName("2nd coat"), std::string("M_2nd_coat"));
        QCOMPARE(materialXName(""), std::string("M_"));
        Material m;
        m.name = "A <b> & \"c\" -- d";
        m.texture(TextureSlot::BaseColor).path = "/t/x.png";
        std::array<std::string, kTextureSlotCount> files{};
        files[size_t(TextureSlot::BaseColor)] = "R&D \"final\".png";
        const std::string doc = documentOf(m, nullptr, files);
        QVERIFY2(contains(doc, R"(value="R&amp;D &quot;final&quot;.png")"), doc.c_str());
        QVERIFY2(contains(doc, R"(<surfacematerial name="A__b_____c_____d")"), doc.c_str());
        // The comment naming the material holds no "--" (XML forbids it inside comments).
        const size_t comment = doc.find("<!--");
        QVERIFY(comment != std::string::npos);
        QVERIFY(doc.substr(comment + 4, doc.find("-->", comment) - comment - 4).find("--") == std::string::npos);
    }

    void anUnknownOcioColourSpaceIsWrittenAndNoted()
    {
        Material m;
        m.texture(TextureSlot::BaseColor) = TextureRef{"/t/a.png", TextureColorSpace::Ocio, "Studio Log"};
        std::array<std::string, kTextureSlotCount> files{};
        files[size_t(TextureSlot::BaseColor)] = "a.png";
        std::vector<std::string> notes;
        const std::string doc = documentOf(m, &notes, files);
        QVERIFY(contains(doc, R"(colorspace="Studio Log")"));
        bool noted = false;
        for (const std::string& n : notes)
            noted = noted || contains(n, "\"Studio Log\" is not one MaterialX knows");
        QVERIFY(noted);
        m.texture(TextureSlot::BaseColor).ocioColorSpace = "ACES - ACEScg";
        QVERIFY(contains(documentOf(m, nullptr, files), R"(colorspace="acescg")"));
    }
};

QTEST_GUILESS_MAIN(MaterialXExportTest)
#include "test_materialx_export.moc"
