#include "gltf/gltf_materials.h"

#include "gltf/gltf_lobe_textures.h"
#include "gltf/gltf_material_factors.h"

#include <algorithm>
#include <cmath>

namespace lookbench {

namespace {

constexpr int kGlNearest = 9728, kGlLinear = 9729, kGlLinearMipmapLinear = 9987, kGlNearestMipmapNearest = 9984;
constexpr int kGlRepeat = 10497, kGlClampToEdge = 33071, kGlMirroredRepeat = 33648;

double number(const tinygltf::Value& v, double fallback)
{
    return v.IsNumber() && std::isfinite(v.GetNumberAsDouble()) ? v.GetNumberAsDouble() : fallback;
}

float clampedFactor(double v, double lo, double hi, double fallback)
{
    return float(std::isfinite(v) ? std::clamp(v, lo, hi) : fallback);
}

// A member of an extension object, or a null Value (Value::Get asserts on non-objects).
const tinygltf::Value& member(const tinygltf::Value& object, const char* key)
{
    static const tinygltf::Value null;
    return object.IsObject() && object.Has(key) ? object.Get(key) : null;
}

bool vec2Of(const tinygltf::Value& v, glm::vec2* out)
{
    if (!v.IsArray() || v.ArrayLen() != 2 || !v.Get(0).IsNumber() || !v.Get(1).IsNumber())
        return false;
    const glm::vec2 r(float(v.Get(0).GetNumberAsDouble()), float(v.Get(1).GetNumberAsDouble()));
    if (!std::isfinite(r.x) || !std::isfinite(r.y))
        return false;
    *out = r;
    return true;
}

} // namespace

bool isSupportedGltfExtension(const std::string& name)
{
    static const char* supported[] = {"KHR_texture_transform", "KHR_mesh_quantization"};
    return isGltfFactorExtension(name) ||
           std::any_of(std::begin(supported), std::end(supported), [&](const char* s) { return name == s; });
}

glm::mat3 textureTransform(const tinygltf::ExtensionMap& extensions, int* texCoord)
{
    const auto it = extensions.find("KHR_texture_transform");
    if (it == extensions.end() || !it->second.IsObject())
        return glm::mat3(1.0f);
    const tinygltf::Value& ext = it->second;
    glm::vec2 offset(0.0f), scale(1.0f);
    vec2Of(member(ext, "offset"), &offset);
    vec2Of(member(ext, "scale"), &scale);
    const float rotation = float(number(member(ext, "rotation"), 0.0));
    const tinygltf::Value& tc = member(ext, "texCoord");
    if (tc.IsNumber()) {
        const double t = tc.GetNumberAsDouble();
        if (t >= 0.0 && t <= 1.0)
            *texCoord = int(t);
    }
    const float c = std::cos(rotation), s = std::sin(rotation);
    // GLM matrices are built column by column; the extension writes rows.
    const glm::mat3 translation(1.0f, 0.0f, 0.0f, 0.0f, 1.0f, 0.0f, offset.x, offset.y, 1.0f);
    const glm::mat3 rotate(c, -s, 0.0f, s, c, 0.0f, 0.0f, 0.0f, 1.0f);
    const glm::mat3 scaling(scale.x, 0.0f, 0.0f, 0.0f, scale.y, 0.0f, 0.0f, 0.0f, 1.0f);
    return translation * rotate * scaling;
}

GltfMaterialMapper::GltfMaterialMapper(const tinygltf::Model& model, const EncodedImages& images, int maxTextureSize,
                                       ModelData* out)
    : m_model(model), m_images(images), m_maxTextureSize(maxTextureSize), m_out(out)
{
}

void GltfMaterialMapper::warn(const std::string& line)
{
    if (m_warned.insert(line).second)
        m_out->warnings.push_back(line);
}

bool GltfMaterialMapper::hasNormalMap(int gltfIndex, int* texCoord) const
{
    if (gltfIndex < 0 || size_t(gltfIndex) >= m_model.materials.size())
        return false;
    const tinygltf::NormalTextureInfo& info = m_model.materials[size_t(gltfIndex)].normalTexture;
    if (info.index < 0 || size_t(info.index) >= m_model.textures.size())
        return false;
    int tc = info.texCoord;
    textureTransform(info.extensions, &tc);
    *texCoord = tc == 1 ? 1 : 0;
    return true;
}

std::shared_ptr<const ModelImage> GltfMaterialMapper::image(int gltfImage, const std::string& use)
{
    if (const auto it = m_decoded.find(gltfImage); it != m_decoded.end())
        return it->second;
    std::shared_ptr<ModelImage> decoded;
    const tinygltf::Image& src = m_model.images[size_t(gltfImage)];
    const std::string label = "image " + std::to_string(gltfImage) +
                              (src.uri.empty() || src.uri.rfind("data:", 0) == 0 ? "" : " ('" + src.uri + "')");
    const size_t index = size_t(gltfImage);
    const bool haveBytes = index < m_images.bytes.size() && !m_images.bytes[index].empty();
    std::string why;
    if (!haveBytes) {
        if (index < m_images.problems.size() && !m_images.problems[index].empty())
            why = m_images.problems[index];
        else if (!src.uri.empty())
            why = externalFileFailure(m_images.fileFailures, src.uri).empty()
                      ? "the file is missing or cannot be read"
                      : "'" + src.uri + "': " + externalFileFailure(m_images.fileFailures, src.uri);
        else
            why = "it has no data";
    } else {
        auto img = std::make_shared<ModelImage>();
        std::vector<std::string> notes;
        if (decodeImage(m_images.bytes[index], m_maxTextureSize, img.get(), &why, &notes)) {
            for (const std::string& note : notes)
                warn(label + ": " + note);
            img->name = !src.uri.empty() && src.uri.rfind("data:", 0) != 0 ? src.uri
                        : !src.name.empty()                                  ? src.name
                                                                             : "image " + std::to_string(gltfImage);
            decoded = img;
        }
    }
    if (!decoded)
        warn(label + " was not loaded (" + why + "); " + use + " left out");
    m_decoded[gltfImage] = decoded;
    return decoded;
}

int GltfMaterialMapper::texture(int gltfTexture, bool srgb, const std::string& use)
{
    if (gltfTexture < 0 || size_t(gltfTexture) >= m_model.textures.size()) {
        warn(use + " names texture " + std::to_string(gltfTexture) + ", which does not exist; left out");
        return -1;
    }
    const auto key = std::make_pair(gltfTexture, srgb);
    if (const auto it = m_textures.find(key); it != m_textures.end())
        return it->second;
    const tinygltf::Texture& tex = m_model.textures[size_t(gltfTexture)];
    int result = -1;
    if (tex.source < 0 || size_t(tex.source) >= m_model.images.size()) {
        // KHR_texture_basisu / EXT_texture_webp put the source in an extension: reported as unsupported.
        warn("texture " + std::to_string(gltfTexture) + " has no usable image (source " + std::to_string(tex.source) +
             "); " + use + " left out");
    } else if (auto pixels = image(tex.source, use)) {
        ModelTexture t;
        t.image = std::move(pixels);
        t.srgb = srgb;
        if (tex.sampler >= 0 && size_t(tex.sampler) < m_model.samplers.size()) {
            const tinygltf::Sampler& s = m_model.samplers[size_t(tex.sampler)];
            auto wrap = [&](int w, const char* axis) {
                if (w == kGlRepeat || w == kGlClampToEdge || w == kGlMirroredRepeat)
                    return w;
                warn("sampler " + std::to_string(tex.sampler) + " has an invalid " + axis + " " + std::to_string(w) +
                     "; REPEAT used");
                return kGlRepeat;
            };
            t.wrapS = wrap(s.wrapS, "wrapS");
            t.wrapT = wrap(s.wrapT, "wrapT");
            if (s.minFilter == -1 || (s.minFilter >= kGlNearestMipmapNearest && s.minFilter <= kGlLinearMipmapLinear) ||
                s.minFilter == kGlNearest || s.minFilter == kGlLinear)
                t.minFilter = s.minFilter == -1 ? kGlLinearMipmapLinear : s.minFilter;
            else
                warn("sampler " + std::to_string(tex.sampler) + " has an invalid minFilter " +
                     std::to_string(s.minFilter) + "; LINEAR_MIPMAP_LINEAR used");
            if (s.magFilter == kGlNearest || s.magFilter == kGlLinear)
                t.magFilter = s.magFilter;
            else if (s.magFilter != -1)
                warn("sampler " + std::to_string(tex.sampler) + " has an invalid magFilter " +
                     std::to_string(s.magFilter) + "; LINEAR used");
        } else if (tex.sampler != -1) {
            warn("texture " + std::to_string(gltfTexture) + " names sampler " + std::to_string(tex.sampler) +
                 ", which does not exist; the default sampler is used");
        }
        t.mipmaps = t.minFilter >= kGlNearestMipmapNearest;
        result = int(m_out->textures.size());
        m_out->textures.push_back(std::move(t));
    }
    m_textures[key] = result;
    return result;
}

ModelTextureBinding GltfMaterialMapper::binding(int index, int texCoord, const tinygltf::ExtensionMap& ext, bool srgb,
                                                const std::string& use)
{
    ModelTextureBinding b;
    if (index == -1)
        return b;
    b.texture = texture(index, srgb, use);
    if (b.texture < 0)
        return b;
    b.uvTransform = textureTransform(ext, &texCoord);
    if (texCoord != 0 && texCoord != 1) {
        warn(use + " uses TEXCOORD_" + std::to_string(texCoord) + "; only sets 0 and 1 are supported, 0 used");
        texCoord = 0;
    }
    b.texCoord = texCoord;
    return b;
}

void GltfMaterialMapper::mapOrm(const tinygltf::Material& m, const std::string& what, ModelMaterial* out)
{
    const tinygltf::TextureInfo& mrInfo = m.pbrMetallicRoughness.metallicRoughnessTexture;
    const tinygltf::OcclusionTextureInfo& occInfo = m.occlusionTexture;
    ModelTextureBinding mr = binding(mrInfo.index, mrInfo.texCoord, mrInfo.extensions, false,
                                     "the metallicRoughness texture of " + what);
    ModelTextureBinding occ = binding(occInfo.index, occInfo.texCoord, occInfo.extensions, false,
                                      "the occlusion texture of " + what);
    // Kept as two bindings: the renderer samples a packed ORM image once when both name it at the
    // same UVs, and two images each at their own UVs otherwise, so no pixels are ever combined.
    out->metallicRoughness = mr;
    out->occlusion = occ;
    out->ormSharedImage = mr.texture >= 0 && occ.texture >= 0 &&
                          m_out->textures[size_t(mr.texture)].image == m_out->textures[size_t(occ.texture)].image;
}

ModelTextureBinding GltfMaterialMapper::extensionBinding(const tinygltf::Material& m, const char* extension,
                                                         const char* key, bool srgb, const std::string& use)
{
    const auto it = m.extensions.find(extension);
    if (it == m.extensions.end())
        return {};
    const tinygltf::Value& info = member(it->second, key);
    if (!info.IsObject())
        return {};
    const tinygltf::Value& index = member(info, "index");
    if (!index.IsNumber() || !std::isfinite(index.GetNumberAsDouble()) || index.GetNumberAsDouble() < 0.0 ||
        index.GetNumberAsDouble() > 1e9) {
        warn(use + " has no valid index; left out");
        return {};
    }
    const tinygltf::Value& tc = member(info, "texCoord");
    const double texCoord = tc.IsNumber() ? tc.GetNumberAsDouble() : 0.0;
    // Inside an extension the textureInfo is a plain value: its own extensions (KHR_texture_transform)
    // become the map binding() reads.
    tinygltf::ExtensionMap nested;
    if (const tinygltf::Value& ext = member(info, "extensions"); ext.IsObject())
        for (const std::string& name : ext.Keys())
            nested[name] = ext.Get(name);
    return binding(int(index.GetNumberAsDouble()), std::isfinite(texCoord) && texCoord >= 0.0 && texCoord < 1e9 ? int(texCoord) : -1,
                   nested, srgb, use);
}

void GltfMaterialMapper::mapLobeTextures(const tinygltf::Material& m, const std::string& what, ModelMaterial* out)
{
    const std::pair<TextureSlot, ModelTextureBinding*> targets[] = {
        {TextureSlot::ClearcoatNormal, &out->clearcoatNormal}, {TextureSlot::Clearcoat, &out->clearcoat},
        {TextureSlot::ClearcoatRoughness, &out->clearcoatRoughness}, {TextureSlot::SheenColor, &out->sheenColor},
        {TextureSlot::SheenRoughness, &out->sheenRoughness}, {TextureSlot::Specular, &out->specular},
        {TextureSlot::SpecularColor, &out->specularColor}, {TextureSlot::Thickness, &out->thickness},
        {TextureSlot::Anisotropy, &out->anisotropy}, {TextureSlot::Iridescence, &out->iridescence},
        {TextureSlot::IridescenceThickness, &out->iridescenceThickness}};
    for (const GltfExtensionTexture& e : kGltfExtensionTextures)
        for (const auto& [slot, binding] : targets)
            if (slot == e.slot)
                *binding = extensionBinding(m, e.extension, e.key, e.srgb, std::string("the ") + e.key + " of " + what);
}

int GltfMaterialMapper::material(int gltfIndex)
{
    if (gltfIndex == -1)
        return -1;
    if (const auto it = m_materials.find(gltfIndex); it != m_materials.end())
        return it->second;
    if (gltfIndex < 0 || size_t(gltfIndex) >= m_model.materials.size()) {
        warn("material " + std::to_string(gltfIndex) + " does not exist; the default material is used");
        m_materials[gltfIndex] = -1;
        return -1;
    }
    const tinygltf::Material& m = m_model.materials[size_t(gltfIndex)];
    const std::string what = "material " + std::to_string(gltfIndex) + (m.name.empty() ? "" : " ('" + m.name + "')");
    ModelMaterial out;
    out.material.name = m.name.empty() ? "material " + std::to_string(gltfIndex) : m.name;
    const tinygltf::PbrMetallicRoughness& pbr = m.pbrMetallicRoughness;
    std::vector<std::string> notes;
    mapGltfFactors(m, what, out.material, &notes);
    for (const std::string& note : notes)
        warn(note);
    out.baseColorFactor = glm::vec4(out.material.baseColor, 1.0f);
    if (pbr.baseColorFactor.size() == 4)
        out.baseColorFactor.a = clampedFactor(pbr.baseColorFactor[3], 0.0, 1.0, 1.0);
    out.baseColor = binding(pbr.baseColorTexture.index, pbr.baseColorTexture.texCoord, pbr.baseColorTexture.extensions,
                            true, "the base colour texture of " + what);
    mapOrm(m, what, &out);
    out.normal = binding(m.normalTexture.index, m.normalTexture.texCoord, m.normalTexture.extensions, false,
                         "the normal texture of " + what);
    out.emissive = binding(m.emissiveTexture.index, m.emissiveTexture.texCoord, m.emissiveTexture.extensions, true,
                           "the emissive texture of " + what);
    for (const auto& [name, value] : m.extensions)
        if (!isSupportedGltfExtension(name))
            warn(what + " uses the unsupported extension " + name + "; ignored");
    mapLobeTextures(m, what, &out);
    if (m.alphaMode == "MASK")
        out.alphaMode = AlphaMode::Mask;
    else if (m.alphaMode == "BLEND")
        out.alphaMode = AlphaMode::Blend;
    else if (m.alphaMode != "OPAQUE")
        warn(what + " has an invalid alphaMode '" + m.alphaMode + "'; OPAQUE used");
    out.alphaCutoff = clampedFactor(m.alphaCutoff, 0.0, 1.0, 0.5);
    out.doubleSided = m.doubleSided;
    const int index = int(m_out->materials.size());
    m_out->materials.push_back(std::move(out));
    m_materials[gltfIndex] = index;
    return index;
}

} // namespace lookbench
