// MaterialX 1.39 export of a material (see materialx_export.h).
#include "material/materialx_export.h"

#include "core/atomic_file.h"
#include "core/input_file.h"
#include "material/material_json.h"
#include "material/material_lobes.h"
#include "material/material_parameters.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

namespace lookbench {
namespace fs = std::filesystem;

namespace {

struct MxInput {
    std::string name, type, value, nodename, colorspace;
};

MxInput valueInput(std::string name, std::string type, std::string value)
{
    return MxInput{std::move(name), std::move(type), std::move(value), {}, {}};
}

MxInput linkInput(std::string name, std::string type, std::string node)
{
    return MxInput{std::move(name), std::move(type), {}, std::move(node), {}};
}

struct MxNode {
    std::string category, name, type;
    std::vector<MxInput> inputs;
    std::vector<std::pair<std::string, std::string>> attributes;
};

std::string xmlEscaped(const std::string& text)
{
    std::string out;
    for (char c : text) {
        switch (c) {
        case '&':
            out += "&amp;";
            break;
        case '<':
            out += "&lt;";
            break;
        case '>':
            out += "&gt;";
            break;
        case '"':
            out += "&quot;";
            break;
        case '\'':
            out += "&apos;";
            break;
        default:
            out += c;
        }
    }
    return out;
}

// A comment's text may not hold "--" (XML forbids it).
std::string commentSafe(std::string text)
{
    for (size_t at; (at = text.find("--")) != std::string::npos;)
        text.replace(at, 2, "- -");
    return text;
}

std::string formatNumber(float value)
{
    return nlohmann::json(shortestDouble(value)).dump();
}

std::string formatVector(const float* v, int n)
{
    std::string out;
    for (int i = 0; i < n; ++i)
        out += (i ? ", " : "") + formatNumber(v[i]);
    return out;
}

// A parameter's value as MaterialX text, and its MaterialX type.
std::pair<std::string, std::string> parameterValue(const Material& m, const MaterialParameter& p)
{
    switch (p.kind) {
    case ParameterKind::Number:
        return {formatNumber(m.*p.number), "float"};
    case ParameterKind::Integer:
        return {std::to_string(m.*p.integer), "integer"};
    case ParameterKind::Boolean:
        return {m.*p.boolean ? "true" : "false", "boolean"};
    case ParameterKind::Colour:
        return {formatVector(&(m.*p.colour).x, 3), "color3"};
    case ParameterKind::Vec2:
        return {formatVector(&(m.*p.vec2).x, 2), "vector2"};
    }
    return {};
}

const MaterialParameter* surfaceParameter(const char* input)
{
    for (const MaterialParameter& p : materialParameters())
        if (p.mtlx.place == MaterialXPlace::Surface && std::string_view(p.mtlx.input) == input)
            return &p;
    return nullptr;
}

// MaterialX's name for a colour space (its default colour management knows these), or "" when there is
// none: the OCIO name is then written as it is and noted.
std::string materialXColourSpace(const TextureRef& t)
{
    switch (t.colorSpace) {
    case TextureColorSpace::Srgb:
        return "srgb_texture";
    case TextureColorSpace::Linear:
    case TextureColorSpace::Raw:
        return "lin_rec709"; // no conversion in a lin_rec709 document
    case TextureColorSpace::Ocio:
        break;
    }
    std::string name;
    for (unsigned char c : t.ocioColorSpace)
        name += char(std::tolower(c));
    static const std::map<std::string, std::string> known = {
        {"srgb", "srgb_texture"},
        {"srgb - texture", "srgb_texture"},
        {"srgb_texture", "srgb_texture"},
        {"utility - srgb - texture", "srgb_texture"},
        {"linear", "lin_rec709"},
        {"lin_srgb", "lin_rec709"},
        {"lin_rec709", "lin_rec709"},
        {"linear rec.709 (srgb)", "lin_rec709"},
        {"utility - linear - srgb", "lin_rec709"},
        {"raw", "lin_rec709"},
        {"utility - raw", "lin_rec709"},
        {"acescg", "acescg"},
        {"aces - acescg", "acescg"},
        {"lin_ap1", "acescg"},
        {"acescg (lin_ap1)", "acescg"},
        {"g22_rec709", "g22_rec709"},
    };
    const auto it = known.find(name);
    return it == known.end() ? std::string() : it->second;
}

class GraphWriter {
  public:
    GraphWriter(const Material& m, const std::array<std::string, kTextureSlotCount>& files,
                std::vector<std::string>* notes)
        : m_material(m), m_files(files), m_notes(notes)
    {
    }

    std::string write()
    {
        addUvTransform();
        addBaseColour();
        addOrm();
        addSeparateMaps();
        addLobeTextures();
        addNormal(TextureSlot::Normal, "N_normal", "geometry_normal");
        if (m_material.clearcoat > 0.0f)
            addNormal(TextureSlot::ClearcoatNormal, "N_coat_normal", "geometry_coat_normal");
        addEmission();
        addSurfaceAndMaterial();
        return text();
    }

  private:
    const std::string& file(TextureSlot s) const { return m_files[size_t(s)]; }

    void note(const std::string& text)
    {
        m_noteLines.push_back(text);
        if (m_notes)
            m_notes->push_back(text);
    }

    std::string add(MxNode node)
    {
        m_names.insert(node.name);
        m_nodes.push_back(std::move(node));
        return m_nodes.back().name;
    }

    // uv' = uv * tiling + offset, as the renderer's vertex shader does; none when it is the identity.
    void addUvTransform()
    {
        const Material& m = m_material;
        if (m.uvTiling == glm::vec2(1.0f) && m.uvOffset == glm::vec2(0.0f))
            return;
        add({"texcoord", "N_uv", "vector2", {valueInput("index", "integer", "0")}, {}});
        add({"multiply",
             "N_uv_tiled",
             "vector2",
             {linkInput("in1", "vector2", "N_uv"), valueInput("in2", "vector2", formatVector(&m.uvTiling.x, 2))},
             {}});
        m_texcoord = add(
            {"add",
             "N_uv_transformed",
             "vector2",
             {linkInput("in1", "vector2", "N_uv_tiled"), valueInput("in2", "vector2", formatVector(&m.uvOffset.x, 2))},
             {}});
    }

    std::string addImage(TextureSlot slot, const std::string& type)
    {
        const TextureRef& t = m_material.texture(slot);
        const bool colour = type == "color3";
        std::string space = colour ? materialXColourSpace(t) : "raw";
        if (colour && space.empty()) {
            space = t.ocioColorSpace;
            note(std::string("textures.") + textureSlotName(slot) + ": colour space \"" + t.ocioColorSpace +
                 "\" is not one MaterialX knows: written as it is, for a host with the same OCIO config");
        }
        if (!colour && t.colorSpace != TextureColorSpace::Raw)
            note(std::string("textures.") + textureSlotName(slot) +
                 ": data map read raw (MaterialX converts no vector image); the material marks it otherwise");
        MxNode image{"image",
                     std::string("N_") + textureSlotName(slot) + "_image",
                     type,
                     {MxInput{"file", "filename", file(slot), {}, space}},
                     {}};
        if (!m_texcoord.empty())
            image.inputs.push_back(linkInput("texcoord", "vector2", m_texcoord));
        return add(std::move(image));
    }

    // factor * texture for surface input `input` (the factor is the table's row for it).
    void connectMultiplied(const char* input, const std::string& textureNode, const std::string& type)
    {
        const MaterialParameter* p = surfaceParameter(input);
        const std::string factor = p ? parameterValue(m_material, *p).first : "1";
        m_connections[input] = add({"multiply",
                                    std::string("N_") + input,
                                    type,
                                    {linkInput("in1", type, textureNode), valueInput("in2", type, factor)},
                                    {}});
    }

    void addBaseColour()
    {
        if (file(TextureSlot::BaseColor).empty())
            return;
        connectMultiplied("base_color", addImage(TextureSlot::BaseColor, "color3"), "color3");
    }

    // ORM: red ambient occlusion (OpenPBR has no input), green roughness, blue metalness.
    void addOrm()
    {
        if (file(TextureSlot::Orm).empty())
            return;
        // A separate roughness or metallic map wins over the ORM's channel (addSeparateMaps), as on load.
        const bool ownRoughness = !file(TextureSlot::Roughness).empty(), ownMetallic = !file(TextureSlot::Metallic).empty();
        if (ownRoughness && ownMetallic)
            return;
        const std::string orm = addImage(TextureSlot::Orm, "vector3");
        if (!ownRoughness) {
            const std::string roughness = add({"extract",
                                               "N_orm_roughness",
                                               "float",
                                               {linkInput("in", "vector3", orm), valueInput("index", "integer", "1")},
                                               {}});
            connectMultiplied("specular_roughness", roughness, "float");
        }
        if (!ownMetallic) {
            const std::string metalness = add({"extract",
                                               "N_orm_metalness",
                                               "float",
                                               {linkInput("in", "vector3", orm), valueInput("index", "integer", "2")},
                                               {}});
            connectMultiplied("base_metalness", metalness, "float");
        }
        note("textures.orm: its red channel (ambient occlusion) has no OpenPBR input and is not wired");
    }

    // One channel (0 R .. 3 A) of a slot's image as a float node.
    std::string addChannel(TextureSlot slot, int channel)
    {
        const char* type = channel == 3 ? "vector4" : "vector3";
        const std::string image = addImage(slot, type);
        return add({"extract",
                    std::string("N_") + textureSlotName(slot) + "_channel",
                    "float",
                    {linkInput("in", type, image), valueInput("index", "integer", std::to_string(channel))},
                    {}});
    }

    // Separate roughness / metallic maps: the chosen channel times the factor; occlusion has no input.
    void addSeparateMaps()
    {
        if (!file(TextureSlot::Roughness).empty())
            connectMultiplied("specular_roughness",
                              addChannel(TextureSlot::Roughness, int(m_material.texture(TextureSlot::Roughness).channel)),
                              "float");
        if (!file(TextureSlot::Metallic).empty())
            connectMultiplied("base_metalness",
                              addChannel(TextureSlot::Metallic, int(m_material.texture(TextureSlot::Metallic).channel)),
                              "float");
        if (!file(TextureSlot::Occlusion).empty())
            note("textures.occlusion: ambient occlusion has no OpenPBR input and is not wired");
    }

    // The lobes' factor textures, glTF's channels, each times its factor on the OpenPBR input the
    // table maps the factor to. Sheen has no OpenPBR input here (its factors are attributes too).
    void addLobeTextures()
    {
        if (!file(TextureSlot::Clearcoat).empty())
            connectMultiplied("coat_weight", addChannel(TextureSlot::Clearcoat, 0), "float");
        if (!file(TextureSlot::ClearcoatRoughness).empty())
            connectMultiplied("coat_roughness", addChannel(TextureSlot::ClearcoatRoughness, 1), "float");
        if (!file(TextureSlot::Specular).empty())
            connectMultiplied("specular_weight", addChannel(TextureSlot::Specular, 3), "float");
        if (!file(TextureSlot::SpecularColor).empty())
            connectMultiplied("specular_color", addImage(TextureSlot::SpecularColor, "color3"), "color3");
        if (!file(TextureSlot::Iridescence).empty())
            connectMultiplied("thin_film_weight", addChannel(TextureSlot::Iridescence, 0), "float");
        for (TextureSlot slot : {TextureSlot::SheenColor, TextureSlot::SheenRoughness})
            if (const std::string& f = file(slot); !f.empty()) {
                m_sheenFiles.emplace_back(std::string("lookbench_") + textureSlotName(slot) + "Texture", f);
                note(std::string("textures.") + textureSlotName(slot) +
                     ": sheen has no OpenPBR input here, kept as attribute lookbench_" + textureSlotName(slot) +
                     "Texture = " + f);
            }
    }

    // A tangent-space normal map (the base's or the coat's) into `surfaceInput`; both follow the
    // material's one convention and strength.
    void addNormal(TextureSlot slot, const std::string& prefix, const std::string& surfaceInput)
    {
        if (file(slot).empty())
            return;
        std::string tangentNormal = addImage(slot, "vector3");
        if (m_material.normalConvention == NormalConvention::DirectX) {
            // g' = 1 - g: MaterialX's normalmap reads the OpenGL convention.
            add({"multiply",
                 prefix + "_green_flipped",
                 "vector3",
                 {linkInput("in1", "vector3", tangentNormal), valueInput("in2", "vector3", "1, -1, 1")},
                 {}});
            tangentNormal =
                add({"add",
                     prefix + "_opengl",
                     "vector3",
                     {linkInput("in1", "vector3", prefix + "_green_flipped"), valueInput("in2", "vector3", "0, 1, 0")},
                     {}});
        }
        MxNode map{"normalmap", prefix + "_map", "vector3", {linkInput("in", "vector3", tangentNormal)}, {}};
        for (const MaterialParameter& p : materialParameters())
            if (p.mtlx.place == MaterialXPlace::NodeInput && std::string_view(p.mtlx.node) == "normalmap") {
                const auto [value, type] = parameterValue(m_material, p);
                map.inputs.push_back(valueInput(p.mtlx.input, type, value));
            }
        m_connections[surfaceInput] = add(std::move(map));
    }

    void addEmission()
    {
        if (file(TextureSlot::Emissive).empty())
            return;
        connectMultiplied("emission_color", addImage(TextureSlot::Emissive, "color3"), "color3");
    }

    void addSurfaceAndMaterial()
    {
        const Material& m = m_material;
        std::string materialName = materialXName(m.name);
        while (m_names.count(materialName) || m_names.count("SR_" + materialName))
            materialName += "_material";
        MxNode surface{"open_pbr_surface", "SR_" + materialName, "surfaceshader", {}, {}};
        MxNode material{"surfacematerial", materialName, "material", {}, {}};
        for (const MaterialParameter& p : materialParameters()) {
            const auto [value, type] = parameterValue(m, p);
            switch (p.mtlx.place) {
            case MaterialXPlace::Surface:
                if (const auto it = m_connections.find(p.mtlx.input); it != m_connections.end())
                    surface.inputs.push_back(linkInput(p.mtlx.input, type, it->second));
                else
                    surface.inputs.push_back(valueInput(p.mtlx.input, type, value));
                break;
            case MaterialXPlace::Attribute:
                material.attributes.emplace_back(std::string("lookbench_") + p.key, value);
                note(std::string(p.key) + " = " + value + ": no OpenPBR input, kept as attribute lookbench_" + p.key);
                break;
            case MaterialXPlace::NodeInput:
            case MaterialXPlace::UvTransform:
            case MaterialXPlace::Custom:
            case MaterialXPlace::Anisotropy: // addAnisotropy(), below
            case MaterialXPlace::Unset:
                break; // written with their nodes, below (or not at all: the table's test)
            }
        }
        for (const char* normal : {"geometry_normal", "geometry_coat_normal"})
            if (const auto it = m_connections.find(normal); it != m_connections.end())
                surface.inputs.push_back(linkInput(normal, "vector3", it->second));
        // glTF's coat, and ours, is fixed at IOR 1.5; OpenPBR's default is 1.6.
        if (m.clearcoat > 0.0f)
            surface.inputs.push_back(valueInput("coat_ior", "float", "1.5"));
        addOpacity(surface, material);
        // glTF's sheen is OpenPBR's fuzz: a black sheen colour is no sheen, so the weight is 1 exactly
        // when the colour is not black (the colour and roughness rows write fuzz_color, fuzz_roughness).
        if (sheenOn(m))
            surface.inputs.push_back(valueInput("fuzz_weight", "float", "1.0"));
        // A volume that absorbs: OpenPBR's transmission_color is the colour white light takes at
        // transmission_depth inside, glTF's attenuationColor at attenuationDistance (docs/lobe-volume.md).
        const bool absorbs = volumeOn(m) && std::isfinite(m.attenuationDistance);
        if (absorbs) {
            surface.inputs.push_back(
                valueInput("transmission_color", "color3", formatVector(&m.attenuationColor.x, 3)));
            surface.inputs.push_back(valueInput("transmission_depth", "float", formatNumber(m.attenuationDistance)));
            note("transmission_color: the volume's attenuation colour; OpenPBR has no second tint for the base "
                 "colour's");
        } else if (m.attenuationColor != glm::vec3(1.0f) && std::isfinite(m.attenuationDistance)) {
            note("attenuationColor: no volume (transmission and thickness both needed), not written");
        }
        addAnisotropy(surface);
        addThinFilm(surface);
        // Light through the material takes its base colour, as the renderer's transmission does.
        if (m.transmission > 0.0f && !absorbs) {
            const auto base = m_connections.find("base_color");
            surface.inputs.push_back(base == m_connections.end()
                                         ? valueInput("transmission_color", "color3", formatVector(&m.baseColor.x, 3))
                                         : linkInput("transmission_color", "color3", base->second));
        }
        for (const auto& attribute : m_sheenFiles)
            material.attributes.push_back(attribute);
        if (const std::string& height = file(TextureSlot::Height); !height.empty()) {
            material.attributes.emplace_back("lookbench_heightTexture", height);
            note("textures.height: no OpenPBR input (parallax), kept as attribute lookbench_heightTexture = " + height);
        }
        material.inputs.push_back(linkInput("surfaceshader", "surfaceshader", add(std::move(surface))));
        add(std::move(material));
    }

    // OpenPBR's geometry_opacity is glTF's alpha in BLEND and MASK (MaterialX has no cutoff: the mode
    // and the cutoff are kept as attributes); OPAQUE writes none, its default 1.
    void addOpacity(MxNode& surface, MxNode& material)
    {
        const Material& m = m_material;
        if (m.alphaMode == AlphaMode::Opaque)
            return;
        surface.inputs.push_back(valueInput("geometry_opacity", "float", formatNumber(m.opacity)));
        material.attributes.emplace_back("lookbench_alphaMode", alphaModeName(m.alphaMode));
        note(std::string("alphaMode = ") + alphaModeName(m.alphaMode) +
             ": no MaterialX input, kept as attribute lookbench_alphaMode (geometry_opacity = opacity)");
        if (!file(TextureSlot::BaseColor).empty())
            note("textures.baseColor: its alpha channel is not wired into geometry_opacity");
    }

    // KHR_materials_iridescence's thickness (nm; the map's G from minimum to maximum, the maximum without
    // one) is OpenPBR's thin_film_thickness in micrometres (docs/lobe-iridescence.md).
    void addThinFilm(MxNode& surface)
    {
        const Material& m = m_material;
        if (!iridescenceOn(m))
            return;
        const std::string lo = formatNumber(m.iridescenceThickness.x / 1000.0f);
        const std::string hi = formatNumber(m.iridescenceThickness.y / 1000.0f);
        if (file(TextureSlot::IridescenceThickness).empty()) {
            surface.inputs.push_back(valueInput("thin_film_thickness", "float", hi));
            return;
        }
        const std::string g = addChannel(TextureSlot::IridescenceThickness, 1);
        surface.inputs.push_back(linkInput(
            "thin_film_thickness", "float",
            add({"mix", "N_thin_film_thickness", "float",
                 {valueInput("bg", "float", lo), valueInput("fg", "float", hi), linkInput("mix", "float", g)}, {}})));
    }

    // KHR_materials_anisotropy onto OpenPBR (docs/lobe-anisotropy.md): glTF stretches alpha_t =
    // mix(alpha, 1, s^2) over alpha_b = alpha; OpenPBR has alpha_t = r^2 sqrt(2 / (1 + (1 - a)^2)) and
    // alpha_b = (1 - a) alpha_t. So a = 1 - alpha_b / alpha_t and r = sqrt(alpha_t sqrt((1 + (1 - a)^2) / 2)),
    // the same two alphas. The rotation turns geometry_tangent about the normal (rotate3d, degrees).
    void addAnisotropy(MxNode& surface)
    {
        const Material& m = m_material;
        if (m.anisotropy <= 0.0f)
            return;
        const double r = std::clamp(double(m.roughness), 0.0, 1.0), alpha = r * r;
        const double s = std::clamp(double(m.anisotropy), 0.0, 1.0);
        const double alphaT = alpha + (1.0 - alpha) * s * s;
        const double a = alphaT > 0.0 ? 1.0 - alpha / alphaT : 0.0;
        const double openPbrRoughness = std::sqrt(alphaT * std::sqrt(0.5 * (1.0 + (1.0 - a) * (1.0 - a))));
        surface.inputs.push_back(valueInput("specular_roughness_anisotropy", "float", formatNumber(float(a))));
        for (MxInput& in : surface.inputs)
            if (in.name == "specular_roughness" && in.nodename.empty())
                in.value = formatNumber(float(openPbrRoughness));
        if (m_connections.count("specular_roughness"))
            note("anisotropy: the roughness map is wired as it is; OpenPBR's anisotropy " + formatNumber(float(a)) +
                 " is the factor roughness's (its conversion is not linear in the map)");
        if (!file(TextureSlot::Anisotropy).empty())
            note("textures.anisotropy: the direction map has no OpenPBR input and is not wired");
        if (m.anisotropyRotation == 0.0f)
            return;
        add({"tangent", "N_tangent", "vector3", {valueInput("space", "string", "world")}, {}});
        add({"normal", "N_anisotropy_axis", "vector3", {valueInput("space", "string", "world")}, {}});
        const double degrees = double(m.anisotropyRotation) * 180.0 / 3.14159265358979323846;
        surface.inputs.push_back(linkInput("geometry_tangent", "vector3",
                                           add({"rotate3d",
                                                "N_anisotropy_tangent",
                                                "vector3",
                                                {linkInput("in", "vector3", "N_tangent"),
                                                 valueInput("amount", "float", formatNumber(float(degrees))),
                                                 linkInput("axis", "vector3", "N_anisotropy_axis")},
                                                {}})));
    }

    std::string text() const
    {
        std::ostringstream out;
        out << "<?xml version=\"1.0\"?>\n<materialx version=\"1.39\" colorspace=\"lin_rec709\">\n";
        out << "  <!-- " << commentSafe("\"" + m_material.name + "\", written by Lookbench " LOOKBENCH_VERSION)
            << " -->\n";
        for (const std::string& line : m_noteLines)
            out << "  <!-- " << commentSafe(line) << " -->\n";
        for (const MxNode& node : m_nodes) {
            out << "  <" << node.category << " name=\"" << xmlEscaped(node.name) << "\" type=\"" << node.type << "\"";
            for (const auto& [key, value] : node.attributes)
                out << " " << key << "=\"" << xmlEscaped(value) << "\"";
            out << ">\n";
            for (const MxInput& in : node.inputs) {
                out << "    <input name=\"" << in.name << "\" type=\"" << in.type << "\"";
                if (!in.nodename.empty())
                    out << " nodename=\"" << xmlEscaped(in.nodename) << "\"";
                else
                    out << " value=\"" << xmlEscaped(in.value) << "\"";
                if (!in.colorspace.empty())
                    out << " colorspace=\"" << xmlEscaped(in.colorspace) << "\"";
                out << " />\n";
            }
            out << "  </" << node.category << ">\n";
        }
        out << "</materialx>\n";
        return out.str();
    }

    const Material& m_material;
    const std::array<std::string, kTextureSlotCount>& m_files;
    std::vector<std::string>* m_notes;
    std::vector<std::string> m_noteLines;
    std::vector<MxNode> m_nodes;
    std::set<std::string> m_names;
    std::map<std::string, std::string> m_connections; // surface input -> node feeding it
    std::string m_texcoord;                           // the transformed texcoord node, "" for uv0 as is
    std::vector<std::pair<std::string, std::string>> m_sheenFiles; // attributes naming the sheen textures
};

} // namespace

std::string materialXName(const std::string& text)
{
    std::string name;
    for (unsigned char c : text)
        name += std::isalnum(c) || c == '_' ? char(c) : '_';
    if (name.empty() || std::isdigit(static_cast<unsigned char>(name.front())))
        name = "M_" + name;
    return name;
}

std::string materialXDocument(const Material& material, const std::array<std::string, kTextureSlotCount>& textureFiles,
                              std::vector<std::string>* notes)
{
    return GraphWriter(material, textureFiles, notes).write();
}

std::string exportMaterialX(const MaterialDocument& document, const fs::path& mtlxPath, std::vector<std::string>* notes)
{
    const Material& m = document.material;
    for (const auto& missing : findMissingTextures(m))
        return mtlxPath.string() + ": " + describeMissingTexture(missing);
    const fs::path folder = fs::absolute(mtlxPath).parent_path();
    std::error_code ec;
    fs::create_directories(folder, ec);
    if (ec)
        return folder.string() + ": cannot create the folder: " + ec.message();
    // Textures first, the document last: a reader never finds a document naming a file not yet there.
    std::array<std::string, kTextureSlotCount> files;
    for (size_t i = 0; i < kTextureSlotCount; ++i) {
        const TextureRef& t = m.textures[i];
        if (t.empty())
            continue;
        files[i] =
            mtlxPath.stem().string() + "_" + textureSlotName(TextureSlot(i)) + fs::path(t.path).extension().string();
        std::string bytes;
        if (std::string why = readInputFile(t.path, InputKind::Texture, bytes); !why.empty())
            return t.path + ": " + why;
        if (std::string e = writeFileAtomically(folder / files[i], bytes); !e.empty())
            return e;
    }
    return writeFileAtomically(mtlxPath, materialXDocument(m, files, notes));
}

} // namespace lookbench
