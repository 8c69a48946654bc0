#include "image/hdr_image.h"

#include "core/atomic_file.h"
#include "core/input_file.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <system_error>

namespace lookbench {
namespace fs = std::filesystem;

float srgbToLinear(float c)
{
    return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

float linearToSrgb(float l)
{
    return l <= 0.0031308f ? 12.92f * l : 1.055f * std::pow(l, 1.0f / 2.4f) - 0.055f;
}

namespace {
// Zeroes a NaN, Inf or negative channel value, counting it. Shared by loading and sanitiseImage.
template <typename T>
void sanitiseValue(T& v, HdrLoadReport& report)
{
    if (std::isnan(v)) {
        ++report.nanCount;
        v = 0;
    } else if (std::isinf(v)) {
        ++report.infCount;
        v = 0;
    } else if (v < 0) {
        ++report.negativeCount;
        v = 0;
    } else if (v > T(kMaxHdriRadiance)) {
        ++report.clampedCount;
        v = T(kMaxHdriRadiance);
    }
}

long long zeroedCount(const HdrLoadReport& r)
{
    return r.nanCount + r.infCount + r.negativeCount;
}

std::string sanitiseNote(const HdrLoadReport& r)
{
    return "set " + std::to_string(r.nanCount) + " NaN, " + std::to_string(r.infCount) + " Inf and " +
           std::to_string(r.negativeCount) + " negative channel values to 0";
}

std::string clampNote(const HdrLoadReport& r)
{
    return "clamped " + std::to_string(r.clampedCount) + " channel values above 1e9 to 1e9 (the radiance limit)";
}
} // namespace

void sanitiseImage(HdrImage& image, HdrLoadReport* reportOut)
{
    HdrLoadReport local;
    HdrLoadReport& report = reportOut ? *reportOut : local;
    const long long zeroedBefore = zeroedCount(report), clampedBefore = report.clampedCount;
    report.maxValue = 0.0f;
    for (auto& p : image.pixels)
        for (int c = 0; c < 3; ++c) {
            sanitiseValue(p[c], report);
            report.maxValue = std::max(report.maxValue, p[c]);
        }
    if (zeroedCount(report) > zeroedBefore)
        report.notes.push_back(sanitiseNote(report));
    if (report.clampedCount > clampedBefore)
        report.notes.push_back(clampNote(report));
}

std::string checkImagePixels(long long width, long long height, long long limit, const char* what)
{
    if (width * height <= limit)
        return {};
    return "the image is " + std::to_string(width) + "x" + std::to_string(height) + " (" +
           std::to_string(width * height / 1000000) + " million pixels), more than the " +
           std::to_string(limit / 1000000) + " million " + what;
}

std::optional<HdrImage> loadHdri(const std::string& path, HdrLoadReport* reportOut, std::string* error,
                                 const HdrLoadOptions& options)
{
    HdrLoadReport localReport;
    HdrLoadReport& report = reportOut ? *reportOut : localReport;
    report = HdrLoadReport{};
    report.path = path;
    auto failWith = [&](const std::string& reason) -> std::optional<HdrImage> {
        if (error)
            *error = path + ": " + reason;
        return std::nullopt;
    };
    if (std::string why = checkInputFile(path, options.latLong ? InputKind::Hdri : InputKind::Image); !why.empty())
        return failWith(why);

    // Colour as stored: OpenImageIO would otherwise premultiply a PNG's straight alpha into it.
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    auto input = OIIO::ImageInput::open(path, &config);
    if (!input) {
        std::string why = OIIO::geterror();
        return failWith(why.empty() ? "not an image OpenImageIO can read" : why);
    }
    const OIIO::ImageSpec spec = input->spec();
    report.fileWidth = spec.width;
    report.fileHeight = spec.height;
    report.fileChannels = spec.nchannels;
    report.fileFormat = input->format_name();
    if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0)
        return failWith("image has no pixels (" + std::to_string(spec.width) + "x" + std::to_string(spec.height) + ")");
    // 32768 x 16384 is four times the largest HDRI in common use; beyond it the file is likely corrupt.
    if (spec.width > kMaxImageSide || spec.height > kMaxImageSide)
        return failWith("image of " + std::to_string(spec.width) + "x" + std::to_string(spec.height) +
                        " exceeds " + std::to_string(kMaxImageSide) + " pixels per side");

    const bool integerFormat = spec.format.basetype == OIIO::TypeDesc::UINT8 ||
                               spec.format.basetype == OIIO::TypeDesc::UINT16 ||
                               spec.format.basetype == OIIO::TypeDesc::INT8 ||
                               spec.format.basetype == OIIO::TypeDesc::INT16;
    const std::string colorSpace = spec.get_string_attribute("oiio:ColorSpace");
    report.decodedFromSrgb = integerFormat && colorSpace != "Linear" && colorSpace != "linear";

    if (std::string why = checkImagePixels(spec.width, spec.height,
                                           options.maxWidth > 0 ? kMaxHdriPixels : kMaxWholeImagePixels,
                                           options.maxWidth > 0 ? "an HDRI may have" : "an image read whole may have");
        !why.empty())
        return failWith(why);
    const int factor =
        options.maxWidth > 0 ? std::max(1, (spec.width + options.maxWidth - 1) / options.maxWidth) : 1;
    report.downsampleFactor = factor;
    HdrImage image;
    image.width = std::max(1, spec.width / factor);
    image.height = std::max(1, spec.height / factor);
    const int channels = std::min(spec.nchannels, 3);
    std::vector<float> rows;
    try {
        // Reserved, filled row by row: a header that lies about its size fails at its first row
        // without having touched memory for the whole image.
        image.pixels.reserve(size_t(image.width) * image.height);
        // Read `factor` rows at a time and box-filter them, so a huge file never sits in memory whole.
        rows.resize(size_t(spec.width) * spec.nchannels * factor);
    } catch (const std::bad_alloc&) {
        return failWith("not enough memory for a " + std::to_string(image.width) + "x" + std::to_string(image.height) +
                        " image (" + formatBytes(std::uintmax_t(image.width) * image.height * 12) + ")");
    }
    for (int y = 0; y < image.height; ++y) {
        const int y0 = spec.y + y * factor;
        if (!input->read_scanlines(0, 0, y0, y0 + factor, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, rows.data()))
        {
            const std::string why = input->geterror();
            return failWith("cannot read pixels: " + (why.empty() ? "the file ends early or is corrupt" : why));
        }
        for (int x = 0; x < image.width; ++x) {
            glm::dvec3 sum(0.0);
            for (int dy = 0; dy < factor; ++dy)
                for (int dx = 0; dx < factor; ++dx) {
                    const float* p = &rows[(size_t(dy) * spec.width + size_t(x * factor + dx)) * spec.nchannels];
                    glm::dvec3 v = channels >= 3 ? glm::dvec3(p[0], p[1], p[2]) : glm::dvec3(p[0]);
                    if (report.decodedFromSrgb)
                        for (int c = 0; c < 3; ++c)
                            v[c] = srgbToLinear(float(v[c]));
                    // Non-finite values are zeroed before averaging so one NaN does not spread over a block.
                    for (int c = 0; c < 3; ++c)
                        sanitiseValue(v[c], report);
                    sum += v;
                }
            image.pixels.push_back(glm::vec3(sum / double(factor * factor)));
        }
    }
    input->close();

    for (const auto& p : image.pixels)
        report.maxValue = std::max({report.maxValue, p.r, p.g, p.b});
    if (zeroedCount(report) > 0)
        report.notes.push_back(sanitiseNote(report));
    if (report.clampedCount > 0)
        report.notes.push_back(clampNote(report));
    if (spec.nchannels < 3)
        report.notes.push_back(std::to_string(spec.nchannels) + "-channel image used as grey");
    if (report.decodedFromSrgb)
        report.notes.push_back("8/16-bit image decoded from sRGB to linear (an LDR image has no highlights above 1)");
    if (factor > 1)
        report.notes.push_back("downsampled " + std::to_string(factor) + "x from " + std::to_string(spec.width) + "x" +
                               std::to_string(spec.height) + " (limit " + std::to_string(options.maxWidth) + " wide)");
    if (options.latLong && image.width != 2 * image.height)
        report.notes.push_back("aspect is not 2:1; mapped as lat-long anyway");
    return image;
}

std::string writeExr(const std::string& path, int width, int height, const float* rgb, bool half,
                     const std::vector<std::pair<std::string, std::string>>& attributes)
{
    return replaceFileAtomically(path, [&](const fs::path& temp) -> std::string {
        auto out = OIIO::ImageOutput::create("openexr");
        if (!out)
            return "OpenEXR writer unavailable: " + OIIO::geterror();
        OIIO::ImageSpec spec(width, height, 3, half ? OIIO::TypeDesc::HALF : OIIO::TypeDesc::FLOAT);
        spec.attribute("compression", "zip");
        for (const auto& [key, value] : attributes)
            spec.attribute(key, value);
        if (!out->open(temp.string(), spec))
            return out->geterror();
        if (!out->write_image(OIIO::TypeDesc::FLOAT, rgb))
            return out->geterror();
        if (!out->close())
            return out->geterror();
        return {};
    });
}

} // namespace lookbench
