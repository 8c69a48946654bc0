#include "render/texture_cache.h"

#include "core/input_file.h"
#include "image/rgba_reader.h"
#include "material/orm_packing.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

namespace lookbench::render {
namespace {

std::string keyFor(const TextureRef& ref)
{
    return std::to_string(int(ref.colorSpace)) + ":" + ref.ocioColorSpace + "|" + ref.path;
}

// IEC 61966-2-1 decode, for 16-bit and float files the GL sRGB formats cannot hold.
float decodeSrgb(float v)
{
    return v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f);
}

int mipLevels(int w, int h)
{
    int levels = 1;
    while ((std::max(w, h) >> levels) > 0)
        ++levels;
    return levels;
}

void setSampling(GLuint tex)
{
    glGenerateTextureMipmap(tex);
    glTextureParameteri(tex, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTextureParameteri(tex, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTextureParameteri(tex, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTextureParameteri(tex, GL_TEXTURE_WRAP_T, GL_REPEAT);
    if (epoxy_gl_version() >= 46 || epoxy_has_gl_extension("GL_EXT_texture_filter_anisotropic")) {
        GLfloat maxAniso = 1.0f;
        glGetFloatv(GL_MAX_TEXTURE_MAX_ANISOTROPY, &maxAniso);
        glTextureParameterf(tex, GL_TEXTURE_MAX_ANISOTROPY, std::min(maxAniso, 8.0f));
    }
}

// Loads `ref` into `out`; returns "" or the reason. Notes on what was changed go to *notes.
std::string load(const TextureRef& ref, const OcioConfig* ocio, CachedTexture& out, std::vector<std::string>* notes)
{
    if (std::string why = checkInputFile(ref.path, InputKind::Texture); !why.empty())
        return ref.path + ": " + why;
    std::string why;
    auto in = openImageUnassociated(ref.path, &why);
    if (!in)
        return ref.path + ": cannot open texture (" + why + ")";
    const OIIO::ImageSpec spec = in->spec();
    const bool ocioSpace = ref.colorSpace == TextureColorSpace::Ocio;
    if (ocioSpace && !ocio)
        return ref.path + ": no OCIO config to convert from '" + ref.ocioColorSpace + "'";
    // OCIO conversions run on float pixels, so those files take the float path whatever their depth.
    const bool eightBit = spec.format == OIIO::TypeDesc::UINT8 && !ocioSpace;
    const bool srgb = ref.colorSpace == TextureColorSpace::Srgb;
    GLint maxSize = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxSize);
    RgbaImage image;
    if (std::string e = readRgba(*in, maxSize, !eightBit, image); !e.empty())
        return ref.path + ": " + e;
    for (const std::string& note : image.notes(maxSize))
        notes->push_back(ref.path + ": " + note);
    const int w = image.width, h = image.height;

    out.texture = gl::createTexture(GL_TEXTURE_2D);
    const GLuint tex = out.texture.id();
    const int levels = mipLevels(w, h);
    if (eightBit) {
        glTextureStorage2D(tex, levels, srgb ? GL_SRGB8_ALPHA8 : GL_RGBA8, w, h);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        // Row 0 of the file (its top) becomes t = 0: the glTF UV convention (origin top-left).
        glTextureSubImage2D(tex, 0, 0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, image.texels.data());
    } else {
        float* rgba = reinterpret_cast<float*>(image.texels.data());
        const size_t count = size_t(w) * size_t(h);
        if (ocioSpace) {
            std::vector<float> rgb(count * 3);
            for (size_t i = 0; i < count; ++i)
                for (size_t c = 0; c < 3; ++c)
                    rgb[i * 3 + c] = rgba[i * 4 + c];
            if (std::string e = ocio->convertToWorkingSpace(ref.ocioColorSpace, rgb.data(), count); !e.empty())
                return ref.path + ": " + e;
            for (size_t i = 0; i < count; ++i)
                for (size_t c = 0; c < 3; ++c)
                    rgba[i * 4 + c] = rgb[i * 3 + c];
        }
        // Float files hold linear values already; 16-bit integer files follow the slot's colour space.
        const bool isFloat = spec.format.basetype == OIIO::TypeDesc::FLOAT || spec.format.basetype == OIIO::TypeDesc::HALF;
        if (srgb && !isFloat)
            for (size_t i = 0; i < count * 4; ++i)
                if (i % 4 != 3)
                    rgba[i] = decodeSrgb(rgba[i]);
        glTextureStorage2D(tex, levels, isFloat || srgb || ocioSpace ? GL_RGBA16F : GL_RGBA16, w, h);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
        glTextureSubImage2D(tex, 0, 0, 0, w, h, GL_RGBA, GL_FLOAT, rgba);
    }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    setSampling(tex);
    out.width = w;
    out.height = h;
    out.channels = spec.nchannels;
    return {};
}

} // namespace

GLuint TextureCache::get(const TextureRef& ref)
{
    if (ref.empty())
        return 0;
    const std::string key = keyFor(ref);
    auto it = m_textures.find(key);
    if (it == m_textures.end()) {
        if (ref.colorSpace == TextureColorSpace::Ocio && !m_ocio) {
            std::string why;
            m_ocio = OcioConfig::startup(&why);
            if (!m_ocio && !why.empty())
                m_errors.push_back("OCIO config: " + why);
        }
        CachedTexture t;
        std::string error = load(ref, m_ocio.get(), t, &m_notes);
        if (!error.empty()) {
            t.texture.reset();
            m_errors.push_back(std::move(error));
        }
        it = m_textures.emplace(key, std::move(t)).first;
    }
    return it->second.texture.id();
}

GLuint TextureCache::getOrm(const OrmInputs& inputs)
{
    if (!inputs.hasSeparateMaps())
        return get(inputs.orm);
    const std::string key = inputs.key();
    auto it = m_textures.find(key);
    if (it == m_textures.end()) {
        GLint maxSize = 0;
        glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxSize);
        PackedOrm packed = packOrm(inputs, maxSize);
        m_errors.insert(m_errors.end(), packed.errors.begin(), packed.errors.end());
        m_notes.insert(m_notes.end(), packed.notes.begin(), packed.notes.end());
        CachedTexture t;
        if (packed.width > 0) {
            // 8-bit codes stay RGBA8, as the ORM map alone would load (the same filtering and mips);
            // anything else (16-bit, float, decoded, resampled) is RGBA16. The values are data.
            t.texture = gl::createTexture(GL_TEXTURE_2D);
            const int levels = mipLevels(packed.width, packed.height);
            if (packed.eightBit) {
                std::vector<std::uint8_t> codes(packed.rgba.size());
                for (size_t i = 0; i < codes.size(); ++i)
                    codes[i] = std::uint8_t(std::lround(std::clamp(packed.rgba[i], 0.0f, 1.0f) * 255.0f));
                glTextureStorage2D(t.texture.id(), levels, GL_RGBA8, packed.width, packed.height);
                glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
                glTextureSubImage2D(t.texture.id(), 0, 0, 0, packed.width, packed.height, GL_RGBA, GL_UNSIGNED_BYTE,
                                    codes.data());
            } else {
                glTextureStorage2D(t.texture.id(), levels, GL_RGBA16, packed.width, packed.height);
                glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
                glTextureSubImage2D(t.texture.id(), 0, 0, 0, packed.width, packed.height, GL_RGBA, GL_FLOAT,
                                    packed.rgba.data());
            }
            glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
            setSampling(t.texture.id());
            t.width = packed.width;
            t.height = packed.height;
            t.channels = 3;
        }
        it = m_textures.emplace(key, std::move(t)).first;
    }
    return it->second.texture.id();
}

GLuint TextureCache::white()
{
    if (!m_white.id()) {
        m_white = gl::createTexture(GL_TEXTURE_2D);
        glTextureStorage2D(m_white.id(), 1, GL_RGBA8, 1, 1);
        const std::uint8_t texel[4] = {255, 255, 255, 255};
        glTextureSubImage2D(m_white.id(), 0, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, texel);
        glTextureParameteri(m_white.id(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTextureParameteri(m_white.id(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    }
    return m_white.id();
}

std::vector<std::string> TextureCache::takeErrors()
{
    return std::exchange(m_errors, {});
}

std::vector<std::string> TextureCache::takeNotes()
{
    return std::exchange(m_notes, {});
}

void TextureCache::setOcioConfig(std::shared_ptr<const OcioConfig> config)
{
    if (config != m_ocio)
        clear(); // converted pixels depend on the config
    m_ocio = std::move(config);
}

void TextureCache::clear()
{
    m_textures.clear();
}

} // namespace lookbench::render
