#include "material/orm_packing.h"

#include "core/input_file.h"
#include "image/rgba_reader.h"
#include "material/texture_channels.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace lookbench {
namespace {

struct Loaded {
    int width = 0, height = 0;
    std::vector<float> rgba;
};

float decodeSrgb(float v)
{
    return v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f);
}

// One input as float RGBA; "" or "<path>: <reason>".
std::string loadInput(const TextureRef& ref, int maxSide, Loaded& out, std::vector<std::string>& notes, bool& eightBit)
{
    if (std::string why = checkInputFile(ref.path, InputKind::Texture); !why.empty())
        return ref.path + ": " + why;
    if (ref.colorSpace == TextureColorSpace::Ocio)
        return ref.path + ": an OCIO colour space does not apply to a roughness, metallic or occlusion map "
                          "(use raw)";
    std::string why;
    auto in = openImageUnassociated(ref.path, &why);
    if (!in)
        return ref.path + ": cannot open texture (" + why + ")";
    const OIIO::TypeDesc stored = in->spec().format;
    RgbaImage image;
    if (std::string e = readRgba(*in, maxSide, true, image); !e.empty())
        return ref.path + ": " + e;
    for (const std::string& note : image.notes(maxSide))
        notes.push_back(ref.path + ": " + note);
    out.width = image.width;
    out.height = image.height;
    out.rgba.resize(size_t(image.width) * size_t(image.height) * 4);
    std::memcpy(out.rgba.data(), image.texels.data(), out.rgba.size() * sizeof(float));
    // As the texture cache does: integer files marked sRGB are decoded, float files are linear already.
    const bool isFloat = stored.basetype == OIIO::TypeDesc::FLOAT || stored.basetype == OIIO::TypeDesc::HALF;
    const bool decode = ref.colorSpace == TextureColorSpace::Srgb && !isFloat;
    eightBit = eightBit && stored == OIIO::TypeDesc::UINT8 && image.reduction == 1 && !decode;
    if (decode)
        for (size_t i = 0; i < out.rgba.size(); ++i)
            if (i % 4 != 3)
                out.rgba[i] = decodeSrgb(out.rgba[i]);
    return {};
}

// Channel c of `img` at the centre of texel (x, y) of a width x height grid, bilinear, edges clamped.
float sampleAt(const Loaded& img, int c, int x, int y, int width, int height)
{
    if (img.width == width && img.height == height)
        return img.rgba[(size_t(y) * size_t(width) + size_t(x)) * 4 + size_t(c)];
    const float fx = std::clamp((float(x) + 0.5f) * float(img.width) / float(width) - 0.5f, 0.0f, float(img.width - 1));
    const float fy =
        std::clamp((float(y) + 0.5f) * float(img.height) / float(height) - 0.5f, 0.0f, float(img.height - 1));
    const int x0 = int(fx), y0 = int(fy);
    const int x1 = std::min(x0 + 1, img.width - 1), y1 = std::min(y0 + 1, img.height - 1);
    const float tx = fx - float(x0), ty = fy - float(y0);
    auto at = [&](int px, int py) { return img.rgba[(size_t(py) * size_t(img.width) + size_t(px)) * 4 + size_t(c)]; };
    const float top = at(x0, y0) + (at(x1, y0) - at(x0, y0)) * tx;
    const float bottom = at(x0, y1) + (at(x1, y1) - at(x0, y1)) * tx;
    return top + (bottom - top) * ty;
}

std::string refKey(const TextureRef& r)
{
    return std::to_string(int(r.colorSpace)) + ":" + r.ocioColorSpace + ":" + channelName(r.channel) + "|" + r.path;
}

} // namespace

std::string OrmInputs::key() const
{
    return "orm{" + refKey(orm) + "}{" + refKey(occlusion) + "}{" + refKey(roughness) + "}{" + refKey(metallic) + "}";
}

OrmInputs ormInputs(const Material& m)
{
    return {m.texture(TextureSlot::Orm), m.texture(TextureSlot::Occlusion), m.texture(TextureSlot::Roughness),
            m.texture(TextureSlot::Metallic)};
}

PackedOrm packOrm(const OrmInputs& inputs, int maxSide)
{
    PackedOrm out;
    // Index 0: the ORM map (all three channels); 1..3: the separate maps for R, G, B.
    const std::array<const TextureRef*, 4> refs{&inputs.orm, &inputs.occlusion, &inputs.roughness, &inputs.metallic};
    std::array<Loaded, 4> loaded;
    std::array<bool, 4> ok{};
    for (size_t i = 0; i < refs.size(); ++i) {
        if (refs[i]->empty())
            continue;
        if (std::string e = loadInput(*refs[i], maxSide, loaded[i], out.notes, out.eightBit); !e.empty()) {
            out.errors.push_back(std::move(e));
            continue;
        }
        ok[i] = true;
        out.width = std::max(out.width, loaded[i].width);
        out.height = std::max(out.height, loaded[i].height);
    }
    if (out.width == 0 || out.height == 0)
        return out;
    for (size_t i = 0; i < refs.size(); ++i) {
        if (!ok[i] || (loaded[i].width == out.width && loaded[i].height == out.height))
            continue;
        out.eightBit = false; // bilinear values between the codes
        out.notes.push_back(refs[i]->path + ": " + std::to_string(loaded[i].width) + "x" +
                            std::to_string(loaded[i].height) + " resampled to " + std::to_string(out.width) + "x" +
                            std::to_string(out.height) + " to pack it with the other ORM inputs");
    }
    out.rgba.assign(size_t(out.width) * size_t(out.height) * 4, 1.0f);
    for (int c = 0; c < 3; ++c) {
        // The separate map wins for its channel; otherwise the ORM map's; otherwise 1.
        const size_t separate = size_t(c) + 1;
        const Loaded* source = ok[separate] ? &loaded[separate] : ok[0] ? &loaded[0] : nullptr;
        if (!source)
            continue;
        const int from = ok[separate] ? int(refs[separate]->channel) : c;
        for (int y = 0; y < out.height; ++y)
            for (int x = 0; x < out.width; ++x)
                out.rgba[(size_t(y) * size_t(out.width) + size_t(x)) * 4 + size_t(c)] =
                    sampleAt(*source, from, x, y, out.width, out.height);
    }
    return out;
}

} // namespace lookbench
