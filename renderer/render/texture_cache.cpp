#include "render/texture_cache.h"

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

// Loads `ref` into `out`; returns "" or the reason.
std::string load(const TextureRef& ref, const OcioConfig* ocio, CachedTexture& out)
{
    auto in = OIIO::ImageInput::open(ref.path);
    if (!in) {
        std::string why = OIIO::geterror();
        return ref.path + ": cannot open texture" + (why.empty() ? "" : " (" + why + ")");
    }
    const OIIO::ImageSpec spec = in->spec();
    if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0)
        return ref.path + ": texture has no pixels";
    const int w = spec.width, h = spec.height, channels = std::min(spec.nchannels, 4);
    const bool ocioSpace = ref.colorSpace == TextureColorSpace::Ocio;
    if (ocioSpace && !ocio)
        return ref.path + ": no OCIO config to convert from '" + ref.ocioColorSpace + "'";
    // OCIO conversions run on float pixels, so those files take the float path whatever their depth.
    const bool eightBit = spec.format == OIIO::TypeDesc::UINT8 && !ocioSpace;
    const bool srgb = ref.colorSpace == TextureColorSpace::Srgb;

    // Always expand to RGBA so one upload path serves grey, grey+alpha, RGB and RGBA files; grey
    // replicates into RGB (a height or roughness map read from .r, a grey albedo from .rgb).
    const auto expand = [&](auto* src, auto* dst, auto one) {
        for (size_t i = 0; i < size_t(w) * size_t(h); ++i) {
            const auto* p = src + i * size_t(channels);
            auto* q = dst + i * 4;
            if (channels >= 3) {
                q[0] = p[0], q[1] = p[1], q[2] = p[2];
                q[3] = channels == 4 ? p[3] : one;
            } else {
                q[0] = q[1] = q[2] = p[0];
                q[3] = channels == 2 ? p[1] : one;
            }
        }
    };

    out.texture = gl::createTexture(GL_TEXTURE_2D);
    const GLuint tex = out.texture.id();
    const int levels = mipLevels(w, h);
    if (eightBit) {
        std::vector<std::uint8_t> pixels(size_t(w) * size_t(h) * size_t(channels));
        if (!in->read_image(0, 0, 0, channels, OIIO::TypeDesc::UINT8, pixels.data()))
            return ref.path + ": cannot read texture (" + in->geterror() + ")";
        std::vector<std::uint8_t> rgba(size_t(w) * size_t(h) * 4);
        expand(pixels.data(), rgba.data(), std::uint8_t(255));
        glTextureStorage2D(tex, levels, srgb ? GL_SRGB8_ALPHA8 : GL_RGBA8, w, h);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        // Row 0 of the file (its top) becomes t = 0: the glTF UV convention (origin top-left).
        glTextureSubImage2D(tex, 0, 0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    } else {
        std::vector<float> pixels(size_t(w) * size_t(h) * size_t(channels));
        if (!in->read_image(0, 0, 0, channels, OIIO::TypeDesc::FLOAT, pixels.data()))
            return ref.path + ": cannot read texture (" + in->geterror() + ")";
        std::vector<float> rgba(size_t(w) * size_t(h) * 4);
        expand(pixels.data(), rgba.data(), 1.0f);
        if (ocioSpace) {
            std::vector<float> rgb(size_t(w) * size_t(h) * 3);
            for (size_t i = 0; i < size_t(w) * size_t(h); ++i)
                for (size_t c = 0; c < 3; ++c)
                    rgb[i * 3 + c] = rgba[i * 4 + c];
            if (std::string e = ocio->convertToWorkingSpace(ref.ocioColorSpace, rgb.data(), size_t(w) * size_t(h));
                !e.empty())
                return ref.path + ": " + e;
            for (size_t i = 0; i < size_t(w) * size_t(h); ++i)
                for (size_t c = 0; c < 3; ++c)
                    rgba[i * 4 + c] = rgb[i * 3 + c];
        }
        // Float files hold linear values already; 16-bit integer files follow the slot's colour space.
        const bool isFloat = spec.format.basetype == OIIO::TypeDesc::FLOAT || spec.format.basetype == OIIO::TypeDesc::HALF;
        if (srgb && !isFloat)
            for (size_t i = 0; i < rgba.size(); ++i)
                if (i % 4 != 3)
                    rgba[i] = decodeSrgb(rgba[i]);
        glTextureStorage2D(tex, levels, isFloat || srgb || ocioSpace ? GL_RGBA16F : GL_RGBA16, w, h);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
        glTextureSubImage2D(tex, 0, 0, 0, w, h, GL_RGBA, GL_FLOAT, rgba.data());
    }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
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
        std::string error = load(ref, m_ocio.get(), t);
        if (!error.empty()) {
            t.texture.reset();
            m_errors.push_back(std::move(error));
        }
        it = m_textures.emplace(key, std::move(t)).first;
    }
    return it->second.texture.id();
}

std::vector<std::string> TextureCache::takeErrors()
{
    return std::exchange(m_errors, {});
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
