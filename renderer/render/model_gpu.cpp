#include "render/model_gpu.h"

#include <algorithm>
#include <array>
#include <utility>

namespace lookbench::render {
namespace {

int mipLevels(int w, int h)
{
    int levels = 1;
    while ((std::max(w, h) >> levels) > 0)
        ++levels;
    return levels;
}

gl::Texture uploadTexture(const ModelTexture& t, std::size_t* bytes)
{
    const ModelImage& img = *t.image;
    gl::Texture tex = gl::createTexture(GL_TEXTURE_2D);
    const int levels = t.mipmaps ? mipLevels(img.width, img.height) : 1;
    GLenum internal = GL_RGBA8, type = GL_UNSIGNED_BYTE;
    if (img.bytesPerChannel == 2) {
        internal = GL_RGBA16;
        type = GL_UNSIGNED_SHORT;
    } else if (img.bytesPerChannel == 4) {
        internal = GL_RGBA32F;
        type = GL_FLOAT;
    }
    // sRGB decoding in the sampler exists for 8-bit only; wider colour images are rare in glTF and
    // are then sampled as stored (reported as a limitation, never silently mis-decoded below 8 bit).
    if (t.srgb && img.bytesPerChannel == 1)
        internal = GL_SRGB8_ALPHA8;
    glTextureStorage2D(tex.id(), levels, internal, img.width, img.height);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTextureSubImage2D(tex.id(), 0, 0, 0, img.width, img.height, GL_RGBA, type, img.pixels.data());
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    if (levels > 1)
        glGenerateTextureMipmap(tex.id());
    glTextureParameteri(tex.id(), GL_TEXTURE_WRAP_S, t.wrapS);
    glTextureParameteri(tex.id(), GL_TEXTURE_WRAP_T, t.wrapT);
    glTextureParameteri(tex.id(), GL_TEXTURE_MIN_FILTER, levels > 1 ? t.minFilter : GL_LINEAR);
    glTextureParameteri(tex.id(), GL_TEXTURE_MAG_FILTER, t.magFilter);
    *bytes += img.pixels.size() * (levels > 1 ? 4 : 3) / 3;
    return tex;
}

// The lobes' UV slots and the material texture slot each one feeds.
constexpr std::pair<unsigned, TextureSlot> kLobeUvSlots[] = {
    {kUvClearcoat, TextureSlot::Clearcoat},         {kUvClearcoatRoughness, TextureSlot::ClearcoatRoughness},
    {kUvClearcoatNormal, TextureSlot::ClearcoatNormal}, {kUvSheenColor, TextureSlot::SheenColor},
    {kUvSheenRoughness, TextureSlot::SheenRoughness}, {kUvSpecular, TextureSlot::Specular},
    {kUvSpecularColor, TextureSlot::SpecularColor}, {kUvThickness, TextureSlot::Thickness},
    {kUvAnisotropy, TextureSlot::Anisotropy}, {kUvIridescence, TextureSlot::Iridescence},
    {kUvIridescenceThickness, TextureSlot::IridescenceThickness},
};

// The bindings one material samples through, in UvSlot order (texture -1: slot unused).
struct SlotBindings {
    std::array<ModelTextureBinding, kUvSlotCount> slot;
};

bool sameUvs(const ModelTextureBinding& a, const ModelTextureBinding& b)
{
    return a.texCoord == b.texCoord && a.uvTransform == b.uvTransform;
}

SlotBindings slotBindings(const ModelMaterial& mm, const std::vector<ModelTexture>& textures)
{
    SlotBindings s;
    s.slot[kUvBaseColor] = mm.baseColor;
    s.slot[kUvNormal] = mm.normal;
    s.slot[kUvEmissive] = mm.emissive;
    s.slot[kUvOrm] = mm.metallicRoughness;
    const ModelTextureBinding& mr = mm.metallicRoughness;
    const ModelTextureBinding& occ = mm.occlusion;
    const auto imageOf = [&](const ModelTextureBinding& b) {
        return b.texture >= 0 && size_t(b.texture) < textures.size() ? textures[size_t(b.texture)].image.get() : nullptr;
    };
    // Occlusion in the metallicRoughness image at the same UVs (the packed ORM of most exporters) is
    // the ORM map's R: one fetch, no second texture. Otherwise it gets a map of its own.
    const bool packed = imageOf(occ) && imageOf(occ) == imageOf(mr) && sameUvs(occ, mr);
    if (!packed)
        s.slot[kUvOcclusion] = occ;
    s.slot[kUvClearcoat] = mm.clearcoat;
    s.slot[kUvClearcoatRoughness] = mm.clearcoatRoughness;
    s.slot[kUvClearcoatNormal] = mm.clearcoatNormal;
    s.slot[kUvSheenColor] = mm.sheenColor;
    s.slot[kUvSheenRoughness] = mm.sheenRoughness;
    s.slot[kUvSpecular] = mm.specular;
    s.slot[kUvSpecularColor] = mm.specularColor;
    s.slot[kUvThickness] = mm.thickness;
    s.slot[kUvAnisotropy] = mm.anisotropy;
    s.slot[kUvIridescence] = mm.iridescence;
    s.slot[kUvIridescenceThickness] = mm.iridescenceThickness;
    return s;
}

// Scale and offset alone, the same for every sampled slot on TEXCOORD_0, fit the one tiling/offset of
// the plain permutation; anything else (rotation, per-slot transforms, TEXCOORD_1) needs per-slot UVs.
bool needsPerSlotUvs(const SlotBindings& s, const ModelTextureBinding** common)
{
    *common = nullptr;
    for (const ModelTextureBinding& b : s.slot) {
        if (b.texture < 0)
            continue;
        const glm::mat3& t = b.uvTransform;
        if (b.texCoord != 0 || t[0][1] != 0.0f || t[1][0] != 0.0f)
            return true;
        if (*common && !sameUvs(**common, b))
            return true;
        *common = &b;
    }
    return false;
}

void setUvSlot(MaterialUniforms& u, unsigned slot, const ModelTextureBinding& b)
{
    const glm::mat3& t = b.uvTransform; // column-major: t[column][row]
    u.uvSlots[2 * slot] = glm::vec4(t[0][0], t[1][0], t[2][0], b.texCoord == 1 ? 1.0f : 0.0f);
    u.uvSlots[2 * slot + 1] = glm::vec4(t[0][1], t[1][1], t[2][1], 0.0f);
}

} // namespace

ModelGpu::ModelGpu(const ModelData& model)
{
    std::vector<SlotBindings> bindings;
    std::vector<bool> materialUsesUv1;
    std::vector<bool> textureUsed(model.textures.size(), false);
    for (const ModelMaterial& mm : model.materials) {
        bindings.push_back(slotBindings(mm, model.textures));
        bool uv1 = false;
        for (const ModelTextureBinding& b : bindings.back().slot)
            if (b.texture >= 0 && size_t(b.texture) < textureUsed.size()) {
                textureUsed[size_t(b.texture)] = true;
                uv1 = uv1 || b.texCoord == 1;
            }
        materialUsesUv1.push_back(uv1);
    }

    m_meshes.reserve(model.primitives.size());
    for (const auto& p : model.primitives) {
        const bool wantsUv1 = p.material >= 0 && size_t(p.material) < materialUsesUv1.size() &&
                              materialUsesUv1[size_t(p.material)];
        if (wantsUv1 && !p.mesh.hasUv1) {
            // glTF requires the attribute a texCoord names; reading zeros would smear one texel over
            // the whole primitive, so the first set stands in (reported once per primitive).
            MeshData copy = p.mesh;
            for (Vertex& v : copy.vertices)
                v.uv1 = v.uv0;
            m_meshes.emplace_back(copy);
            m_errors.push_back(model.path + ": " + p.name +
                               " has no TEXCOORD_1 but its material samples it; TEXCOORD_0 used");
        } else {
            m_meshes.emplace_back(p.mesh);
        }
        m_bytes += m_meshes.back().vertexBytes() + m_meshes.back().indexBytes();
    }
    // Only textures a material slot samples are uploaded.
    m_textures.reserve(model.textures.size());
    for (size_t i = 0; i < model.textures.size(); ++i) {
        const ModelTexture& t = model.textures[i];
        if (textureUsed[i] && t.image && t.image->width > 0 && t.image->height > 0 && !t.image->pixels.empty())
            m_textures.push_back(uploadTexture(t, &m_bytes));
        else
            m_textures.emplace_back();
    }
    // What an empty lobe factor slot reads (render/material_gpu.h): the factor alone.
    m_white = gl::createTexture(GL_TEXTURE_2D);
    glTextureStorage2D(m_white.id(), 1, GL_RGBA8, 1, 1);
    const unsigned char white[4] = {255, 255, 255, 255};
    glTextureSubImage2D(m_white.id(), 0, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, white);
    m_default.textures.white = m_white.id();
    const auto textureId = [&](const ModelTextureBinding& b) -> GLuint {
        return b.texture >= 0 && size_t(b.texture) < m_textures.size() ? m_textures[size_t(b.texture)].id() : 0;
    };
    for (size_t i = 0; i < model.materials.size(); ++i) {
        const ModelMaterial& mm = model.materials[i];
        const SlotBindings& s = bindings[i];
        Material g;
        g.material = mm.material;
        g.alphaMode = mm.alphaMode;
        g.doubleSided = mm.doubleSided;
        g.textures.ids[size_t(TextureSlot::BaseColor)] = textureId(s.slot[kUvBaseColor]);
        g.textures.ids[size_t(TextureSlot::Orm)] = textureId(s.slot[kUvOrm]);
        g.textures.ids[size_t(TextureSlot::Normal)] = textureId(s.slot[kUvNormal]);
        g.textures.ids[size_t(TextureSlot::Emissive)] = textureId(s.slot[kUvEmissive]);
        g.textures.occlusion = textureId(s.slot[kUvOcclusion]);
        for (const auto& [uvSlot, slot] : kLobeUvSlots)
            g.textures.ids[size_t(slot)] = textureId(s.slot[uvSlot]);
        g.textures.white = m_white.id();
        // The ORM map's R is occlusion only when the file packed occlusion there; metallicRoughness
        // alone leaves R meaningless, so its strength is zeroed (a separate occlusion map has its own).
        const bool ormHoldsOcclusion = mm.occlusion.texture >= 0 && s.slot[kUvOcclusion].texture < 0;
        if (g.textures[TextureSlot::Orm] && !ormHoldsOcclusion && !g.textures.occlusion)
            g.material.aoStrength = 0.0f;
        const ModelTextureBinding* common = nullptr;
        g.textures.perSlotUvs = needsPerSlotUvs(s, &common);
        g.textures.uv1 = materialUsesUv1[i];
        if (!g.textures.perSlotUvs && common) {
            g.material.uvTiling = glm::vec2(common->uvTransform[0][0], common->uvTransform[1][1]);
            g.material.uvOffset = glm::vec2(common->uvTransform[2][0], common->uvTransform[2][1]);
        }
        g.uniforms = materialUniforms(g.material, g.textures); // anisotropy.w: a direction map is bound
        g.uniforms.baseColorFactor = mm.baseColorFactor;
        g.uniforms.emissive.w = mm.alphaCutoff;
        for (unsigned slot = 0; slot < kUvSlotCount; ++slot)
            if (s.slot[slot].texture >= 0)
                setUvSlot(g.uniforms, slot, s.slot[slot]);
        m_materials.push_back(g);
    }
    m_default.material.baseColor = glm::vec3(1.0f);
    m_default.material.metallic = 1.0f;
    m_default.material.roughness = 1.0f;
    m_default.uniforms = materialUniforms(m_default.material);
}

const ModelGpu::Material& ModelGpu::material(int index) const
{
    return index >= 0 && size_t(index) < m_materials.size() ? m_materials[size_t(index)] : m_default;
}

std::vector<std::string> ModelGpu::takeErrors()
{
    return std::exchange(m_errors, {});
}

} // namespace lookbench::render
