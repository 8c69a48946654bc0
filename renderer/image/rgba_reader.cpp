#include "image/rgba_reader.h"

#include "core/input_file.h"
#include "image/hdr_image.h" // kMaxImageSide

#include <algorithm>
#include <cmath>
#include <cstring>
#include <new>

namespace lookbench {
namespace {

template <typename T>
T toStored(double sum, double count)
{
    if constexpr (std::is_floating_point_v<T>)
        return T(sum / count);
    else
        return T(std::lround(sum / count));
}

// Averages `factor` rows of `channels`-channel texels of type T (already read into `rows`) into one
// output row of RGBA, grey replicated into RGB and alpha 1 where the file has none.
template <typename T>
void reduceRows(const T* rows, int fileWidth, int channels, int factor, int outWidth, T one, T* outRow,
                long long& nonFinite)
{
    for (int x = 0; x < outWidth; ++x) {
        double sum[4] = {0, 0, 0, 0};
        for (int dy = 0; dy < factor; ++dy)
            for (int dx = 0; dx < factor; ++dx) {
                const T* p = rows + (size_t(dy) * size_t(fileWidth) + size_t(x * factor + dx)) * size_t(channels);
                double v[4];
                if (channels >= 3) {
                    v[0] = p[0], v[1] = p[1], v[2] = p[2];
                    v[3] = channels >= 4 ? double(p[3]) : double(one);
                } else {
                    v[0] = v[1] = v[2] = p[0];
                    v[3] = channels == 2 ? double(p[1]) : double(one);
                }
                for (int c = 0; c < 4; ++c) {
                    if constexpr (std::is_floating_point_v<T>)
                        if (!std::isfinite(v[c])) {
                            ++nonFinite;
                            v[c] = 0.0;
                        }
                    sum[c] += v[c];
                }
            }
        for (int c = 0; c < 4; ++c)
            outRow[size_t(x) * 4 + size_t(c)] = toStored<T>(sum[c], double(factor) * double(factor));
    }
}

template <typename T>
std::string readTyped(OIIO::ImageInput& input, const OIIO::ImageSpec& spec, OIIO::TypeDesc type, T one,
                      RgbaImage& out)
{
    const int factor = out.reduction, channels = spec.nchannels;
    std::vector<T> rows;
    try {
        // Reserved, grown row by row: a header that lies about its size fails at its first row.
        out.texels.reserve(size_t(out.width) * size_t(out.height) * 4 * sizeof(T));
        rows.resize(size_t(spec.width) * size_t(channels) * size_t(factor));
    } catch (const std::bad_alloc&) {
        return "not enough memory for a " + std::to_string(out.width) + "x" + std::to_string(out.height) +
               " texture (" + formatBytes(std::uintmax_t(out.width) * std::uintmax_t(out.height) * 4 * sizeof(T)) + ")";
    }
    const size_t rowBytes = size_t(out.width) * 4 * sizeof(T);
    for (int y = 0; y < out.height; ++y) {
        const int y0 = spec.y + y * factor;
        if (!input.read_scanlines(0, 0, y0, y0 + factor, 0, 0, channels, type, rows.data())) {
            const std::string why = input.geterror();
            return "cannot read pixels: " + (why.empty() ? std::string("the file ends early or is corrupt") : why);
        }
        out.texels.resize(out.texels.size() + rowBytes);
        reduceRows(rows.data(), spec.width, channels, factor, out.width, one,
                   reinterpret_cast<T*>(out.texels.data() + size_t(y) * rowBytes), out.nonFiniteCount);
    }
    return {};
}

} // namespace

std::vector<std::string> RgbaImage::notes(int maxSide) const
{
    std::vector<std::string> out;
    if (reduction > 1)
        out.push_back("reduced " + std::to_string(reduction) + "x from " + std::to_string(fileWidth) + "x" +
                      std::to_string(fileHeight) + " to " + std::to_string(width) + "x" + std::to_string(height) +
                      " to fit the GPU limit of " + std::to_string(maxSide) + " per side");
    if (nonFiniteCount > 0)
        out.push_back("set " + std::to_string(nonFiniteCount) + " NaN or Inf channel values to 0");
    return out;
}

const OIIO::ImageSpec& unassociatedAlphaConfig()
{
    static const OIIO::ImageSpec config = [] {
        OIIO::ImageSpec c;
        c.attribute("oiio:UnassociatedAlpha", 1);
        return c;
    }();
    return config;
}

std::unique_ptr<OIIO::ImageInput> openImageUnassociated(const std::string& path, std::string* error)
{
    auto input = OIIO::ImageInput::open(path, &unassociatedAlphaConfig());
    if (!input && error) {
        const std::string why = OIIO::geterror();
        *error = why.empty() ? "not an image OpenImageIO can read" : why;
    }
    return input;
}

std::string readRgba(OIIO::ImageInput& input, int maxSide, bool forceFloat, RgbaImage& out)
{
    const OIIO::ImageSpec& spec = input.spec();
    out = RgbaImage{};
    out.fileWidth = spec.width;
    out.fileHeight = spec.height;
    out.fileChannels = spec.nchannels;
    if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0 || spec.depth > 1)
        return "the image has no pixels (" + std::to_string(spec.width) + "x" + std::to_string(spec.height) + ")";
    if (spec.width > kMaxImageSide || spec.height > kMaxImageSide)
        return "the image is " + std::to_string(spec.width) + "x" + std::to_string(spec.height) + ", more than " +
               std::to_string(kMaxImageSide) + " pixels per side";
    if (std::string why = checkImagePixels(spec.width, spec.height, kMaxWholeImagePixels, "a texture may have");
        !why.empty())
        return why;
    maxSide = std::max(1, maxSide);
    out.reduction = std::max((spec.width + maxSide - 1) / maxSide, (spec.height + maxSide - 1) / maxSide);
    out.width = std::max(1, spec.width / out.reduction);
    out.height = std::max(1, spec.height / out.reduction);

    const bool isFloat = spec.format.basetype == OIIO::TypeDesc::FLOAT ||
                         spec.format.basetype == OIIO::TypeDesc::HALF ||
                         spec.format.basetype == OIIO::TypeDesc::DOUBLE;
    if (forceFloat || isFloat || spec.format.size() > 2) {
        out.bytesPerChannel = 4;
        return readTyped<float>(input, spec, OIIO::TypeDesc::FLOAT, 1.0f, out);
    }
    if (spec.format.size() == 2) {
        out.bytesPerChannel = 2;
        return readTyped<std::uint16_t>(input, spec, OIIO::TypeDesc::UINT16, std::uint16_t(65535), out);
    }
    out.bytesPerChannel = 1;
    return readTyped<std::uint8_t>(input, spec, OIIO::TypeDesc::UINT8, std::uint8_t(255), out);
}

} // namespace lookbench
