#include "render/model_gpu.h"

#include <algorithm>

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

} // namespace

ModelGpu::ModelGpu(const ModelData& model)
{
    m_meshes.reserve(model.primitives.size());
    for (const auto& p : model.primitives) {
        m_meshes.emplace_back(p.mesh);
        m_bytes += m_meshes.back().vertexBytes() + m_meshes.back().indexBytes();
    }
    m_textures.reserve(model.textures.size());
    for (const auto& t : model.textures) {
        if (t.image && t.image->width > 0 && t.image->height > 0 && !t.image->pixels.empty())
            m_textures.push_back(uploadTexture(t, &m_bytes));
        else
            m_textures.emplace_back();
    }
    const auto textureId = [&](const ModelTextureBinding& b) -> GLuint {
        return b.texture >= 0 && size_t(b.texture) < m_textures.size() ? m_textures[size_t(b.texture)].id() : 0;
    };
    bool warnedUv1 = false, warnedTransform = false;
    for (const ModelMaterial& mm : model.materials) {
        Material g;
        g.material = mm.material;
        g.alphaMode = mm.alphaMode;
        g.doubleSided = mm.doubleSided;
        g.textures.ids[size_t(TextureSlot::BaseColor)] = textureId(mm.baseColor);
        // Our ORM slot multiplies roughness by G and metallic by B, so it is bound only when it holds
        // metallic-roughness; without occlusion in R the AO strength is zeroed.
        if (mm.ormHasMetallicRoughness)
            g.textures.ids[size_t(TextureSlot::Orm)] = textureId(mm.orm);
        if (!mm.ormHasOcclusion)
            g.material.aoStrength = 0.0f;
        g.textures.ids[size_t(TextureSlot::Normal)] = textureId(mm.normal);
        g.textures.ids[size_t(TextureSlot::Emissive)] = textureId(mm.emissive);
        // One UV transform serves every slot in our program: take the base colour's (scale and offset).
        const glm::mat3& t = mm.baseColor.uvTransform;
        g.material.uvTiling = glm::vec2(t[0][0], t[1][1]);
        g.material.uvOffset = glm::vec2(t[2][0], t[2][1]);
        if (!warnedTransform && (t[0][1] != 0.0f || t[1][0] != 0.0f)) {
            m_errors.push_back(model.path + ": KHR_texture_transform rotation is not supported (ignored)");
            warnedTransform = true;
        }
        for (const auto* b : {&mm.baseColor, &mm.orm, &mm.normal, &mm.emissive})
            if (!warnedUv1 && b->texture >= 0 && b->texCoord != 0) {
                m_errors.push_back(model.path + ": textures on TEXCOORD_1 are drawn with TEXCOORD_0");
                warnedUv1 = true;
            }
        g.uniforms = materialUniforms(g.material);
        g.uniforms.baseColorFactor = mm.baseColorFactor;
        g.uniforms.emissive.w = mm.alphaCutoff;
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
