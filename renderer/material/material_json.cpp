#include "material/material_json.h"

#include "core/atomic_file.h"
#include "core/document_paths.h"
#include "core/input_file.h"
#include "core/json_fields.h"
#include "core/json_text.h"
#include "material/material_parameters.h"
#include "material/texture_channels.h"

#include <charconv>
#include <cmath>
#include <cstdlib>

namespace lookbench {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr const char* kSlotNames[kTextureSlotCount] = {"baseColor", "orm", "normal", "height", "emissive",
                                                          "clearcoatNormal", "thickness",
                                                          // The lobes' factor textures (glTF's <name>Texture).
                                                          "clearcoat", "clearcoatRoughness", "sheenColor",
                                                          "sheenRoughness", "specular", "specularColor",
                                                          // Separate maps with a channel each.
                                                          "roughness", "metallic", "occlusion", "anisotropy",
                                                          "iridescence", "iridescenceThickness"};
constexpr const char* kColorSpaceNames[] = {"srgb", "linear", "raw", "ocio"};

TextureColorSpace colorSpaceFromName(const std::string& name, const std::string& field)
{
    for (size_t i = 0; i < std::size(kColorSpaceNames); ++i)
        if (name == kColorSpaceNames[i])
            return TextureColorSpace(i);
    throw FieldError{field, "unknown colour space \"" + name + "\" (expected srgb, linear, raw or ocio)"};
}

void readTexture(const json& value, json& rest, const std::string& prefix, TextureRef& out, const fs::path& folder,
                 bool readsChannel)
{
    if (!value.is_object())
        throw FieldError{prefix.substr(0, prefix.size() - 1), "expected an object, got " + jsonTypeName(value)};
    ObjectReader r(value, rest, prefix);
    std::string path;
    r.string("path", path);
    if (path.find('\0') != std::string::npos)
        throw FieldError{r.field("path"), "contains a NUL character"};
    out.path = resolveTexturePath(path, folder);
    std::string space;
    r.string("colorSpace", space);
    if (!space.empty())
        out.colorSpace = colorSpaceFromName(space, r.field("colorSpace"));
    r.string("ocioColorSpace", out.ocioColorSpace);
    if (out.colorSpace == TextureColorSpace::Ocio && out.ocioColorSpace.empty())
        throw FieldError{r.field("ocioColorSpace"), "required when colorSpace is \"ocio\""};
    if (!readsChannel)
        return; // a "channel" elsewhere is kept as an unknown field
    std::string channel;
    r.string("channel", channel);
    if (channel.empty())
        return;
    const auto c = channelFromName(channel);
    if (!c)
        throw FieldError{r.field("channel"), "unknown channel \"" + channel + "\" (expected r, g, b or a)"};
    out.channel = *c;
}

void readSchemaVersion(const json& root, json& rest)
{
    const auto it = root.find("schemaVersion");
    if (it == root.end())
        throw FieldError{"schemaVersion", "missing (a Lookbench material file starts with \"schemaVersion\": 1)"};
    if (isHugeInteger(*it))
        throw FieldError{"schemaVersion", "an integer beyond 64 bits is newer than this Lookbench reads (up to " +
                                              std::to_string(kMaterialSchemaVersion) + "); update Lookbench"};
    if (!it->is_number_integer())
        throw FieldError{"schemaVersion", "expected an integer, got " + jsonTypeName(*it)};
    const long long version = integerValue(*it);
    if (version > kMaterialSchemaVersion)
        throw FieldError{"schemaVersion", "version " + integerText(*it) +
                                              " is newer than this Lookbench reads (up to " +
                                              std::to_string(kMaterialSchemaVersion) + "); update Lookbench"};
    if (version < 1)
        throw FieldError{"schemaVersion", "must be at least 1, got " + integerText(*it)};
    rest.erase("schemaVersion");
}

void readDocument(const json& root, MaterialDocument& doc, const fs::path& folder)
{
    if (!root.is_object())
        throw FieldError{"(document)", "expected a JSON object, got " + jsonTypeName(root)};
    json rest = root;
    readSchemaVersion(root, rest);
    Material& m = doc.material;
    ObjectReader r(root, rest, "");
    r.string("name", m.name);
    for (const MaterialParameter& p : materialParameters())
        switch (p.kind) {
        case ParameterKind::Number: r.number(p.key, m.*p.number, p.min, p.max); break;
        case ParameterKind::Integer: r.integer(p.key, m.*p.integer, int(p.min), int(p.max)); break;
        case ParameterKind::Boolean: r.boolean(p.key, m.*p.boolean); break;
        case ParameterKind::Colour: r.vector<3>(p.key, m.*p.colour, p.min, p.max); break;
        case ParameterKind::Vec2: r.vector<2>(p.key, m.*p.vec2, p.min, p.max); break;
        }
    if (m.parallaxMaxSteps < m.parallaxMinSteps)
        throw FieldError{"parallaxMaxSteps", "must be at least parallaxMinSteps (" +
                                                 std::to_string(m.parallaxMinSteps) + "), got " +
                                                 std::to_string(m.parallaxMaxSteps)};
    std::string convention;
    r.string("normalConvention", convention);
    if (convention == "directx")
        m.normalConvention = NormalConvention::DirectX;
    else if (convention == "opengl")
        m.normalConvention = NormalConvention::OpenGL;
    else if (!convention.empty())
        throw FieldError{"normalConvention", "unknown value \"" + convention + "\" (expected opengl or directx)"};

    std::string alphaMode;
    r.string("alphaMode", alphaMode);
    if (!alphaMode.empty()) {
        const std::optional<AlphaMode> mode = alphaModeFromName(alphaMode);
        if (!mode)
            throw FieldError{"alphaMode", "unknown value \"" + alphaMode + "\" (expected opaque, mask or blend)"};
        m.alphaMode = *mode;
    }

    if (const json* textures = r.take("textures")) {
        if (!textures->is_object())
            throw FieldError{"textures", "expected an object, got " + jsonTypeName(*textures)};
        json texturesRest = *textures;
        for (size_t i = 0; i < kTextureSlotCount; ++i) {
            const auto it = textures->find(kSlotNames[i]);
            if (it == textures->end())
                continue;
            json slotRest = *it;
            readTexture(*it, slotRest, std::string("textures.") + kSlotNames[i] + ".", m.textures[i], folder,
                        isOrmChannelSlot(TextureSlot(i)));
            if (slotRest.empty())
                texturesRest.erase(kSlotNames[i]);
            else
                texturesRest[kSlotNames[i]] = std::move(slotRest);
        }
        if (!texturesRest.empty())
            rest["textures"] = std::move(texturesRest);
    }
    doc.unknownFields = std::move(rest);
}

json textureToJson(const TextureRef& t, const json& unknown, const fs::path& folder, bool writesChannel)
{
    json out = unknown.is_object() ? unknown : json::object();
    const std::string path = portablePath(t.path, folder);
    out["path"] = path;
    out["colorSpace"] = colorSpaceName(t.colorSpace);
    if (t.colorSpace == TextureColorSpace::Ocio || !t.ocioColorSpace.empty())
        out["ocioColorSpace"] = t.ocioColorSpace;
    if (writesChannel)
        out["channel"] = channelName(t.channel);
    return out;
}

} // namespace

double shortestDouble(float value)
{
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
    return std::strtod(std::string(buffer, result.ptr).c_str(), nullptr);
}

const char* textureSlotName(TextureSlot slot)
{
    return kSlotNames[size_t(slot)];
}

std::optional<TextureSlot> textureSlotFromName(const std::string& name)
{
    for (size_t i = 0; i < kTextureSlotCount; ++i)
        if (name == kSlotNames[i])
            return TextureSlot(i);
    return std::nullopt;
}

const char* alphaModeName(AlphaMode mode)
{
    switch (mode) {
    case AlphaMode::Mask: return "mask";
    case AlphaMode::Blend: return "blend";
    case AlphaMode::Opaque: break;
    }
    return "opaque";
}

std::optional<AlphaMode> alphaModeFromName(const std::string& name)
{
    for (AlphaMode mode : {AlphaMode::Opaque, AlphaMode::Mask, AlphaMode::Blend})
        if (name == alphaModeName(mode))
            return mode;
    return std::nullopt;
}

const char* colorSpaceName(TextureColorSpace space)
{
    return kColorSpaceNames[size_t(space)];
}

std::string resolveTexturePath(const std::string& path, const fs::path& folder)
{
    return resolveDocumentPath(path, folder);
}

std::string describeMissingTexture(const MissingTexture& missing)
{
    return std::string("textures.") + textureSlotName(missing.slot) + ": " + missing.path + ": " + missing.reason;
}

std::vector<MissingTexture> findMissingTextures(const Material& material)
{
    std::vector<MissingTexture> missing;
    for (size_t i = 0; i < kTextureSlotCount; ++i) {
        const std::string& path = material.textures[i].path;
        if (path.empty())
            continue;
        if (std::string why = checkInputFile(path, InputKind::Texture); !why.empty())
            missing.push_back({TextureSlot(i), path, why});
    }
    return missing;
}

std::optional<MaterialDocument> parseMaterial(const std::string& text, const fs::path& sourcePath, std::string* error)
{
    const fs::path folder = fs::absolute(sourcePath).parent_path();
    MaterialDocument doc;
    if (!readJsonDocument(text, sourcePath.string(), "material", error,
                          [&](const json& root) { readDocument(root, doc, folder); }))
        return std::nullopt;
    doc.sourcePath = sourcePath;
    doc.missingTextures = findMissingTextures(doc.material);
    return doc;
}

std::optional<MaterialDocument> loadMaterial(const fs::path& path, std::string* error)
{
    std::string text;
    if (std::string why = readInputFile(path, InputKind::MaterialJson, text); !why.empty()) {
        if (error)
            *error = path.string() + ": " + why;
        return std::nullopt;
    }
    return parseMaterial(text, path, error);
}

std::string materialToJson(const MaterialDocument& document, const fs::path& folder)
{
    const Material& m = document.material;
    json out = document.unknownFields.is_object() ? document.unknownFields : json::object();
    out["schemaVersion"] = kMaterialSchemaVersion;
    out["name"] = m.name;
    for (const MaterialParameter& p : materialParameters())
        switch (p.kind) {
        case ParameterKind::Number:
            // JSON has no infinity: an infinite value (attenuationDistance's default) is left out, read back as it.
            if (std::isfinite(m.*p.number))
                out[p.key] = shortestDouble(m.*p.number);
            else
                out.erase(p.key);
            break;
        case ParameterKind::Integer: out[p.key] = m.*p.integer; break;
        case ParameterKind::Boolean: out[p.key] = m.*p.boolean; break;
        case ParameterKind::Colour: {
            const glm::vec3& c = m.*p.colour;
            out[p.key] = {shortestDouble(c.r), shortestDouble(c.g), shortestDouble(c.b)};
            break;
        }
        case ParameterKind::Vec2: {
            const glm::vec2& v = m.*p.vec2;
            out[p.key] = {shortestDouble(v.x), shortestDouble(v.y)};
            break;
        }
        }
    out["normalConvention"] = m.normalConvention == NormalConvention::DirectX ? "directx" : "opengl";
    out["alphaMode"] = alphaModeName(m.alphaMode);

    json textures = out.contains("textures") && out["textures"].is_object() ? out["textures"] : json::object();
    const fs::path absoluteFolder = fs::absolute(folder).lexically_normal();
    const Material defaults;
    for (size_t i = 0; i < kTextureSlotCount; ++i) {
        if (m.textures[i].empty() && m.textures[i].colorSpace == defaults.textures[i].colorSpace &&
            m.textures[i].ocioColorSpace.empty() && m.textures[i].channel == defaults.textures[i].channel)
            continue; // nothing to say; unknown keys of the slot stay as they were
        const json unknown = textures.contains(kSlotNames[i]) ? textures[kSlotNames[i]] : json::object();
        textures[kSlotNames[i]] =
            textureToJson(m.textures[i], unknown, absoluteFolder, isOrmChannelSlot(TextureSlot(i)));
    }
    if (textures.empty())
        out.erase("textures");
    else
        out["textures"] = std::move(textures);
    return out.dump(2) + "\n";
}

std::string saveMaterial(const MaterialDocument& document, const fs::path& path, const BeforeRenameHook& beforeRename)
{
    const std::string text = materialToJson(document, fs::absolute(path).parent_path());
    if (!beforeRename)
        return writeFileAtomically(path, text);
    return replaceFileAtomically(path, [&](const fs::path& temp) -> std::string {
        std::string error = writeFileAtomically(temp, text);
        if (!error.empty())
            return error;
        // An exception here must not escape past the temporary file's clean-up.
        try {
            return beforeRename(temp);
        } catch (const std::exception& e) {
            return std::string("interrupted: ") + e.what();
        } catch (...) {
            return "interrupted";
        }
    });
}

} // namespace lookbench
