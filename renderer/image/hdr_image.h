#pragma once
// A scene-linear float image (RGB, rows from the TOP as in the file) and HDRI loading through
// OpenImageIO with sanitising: NaN, Inf and negative values become 0 and values above
// kMaxHdriRadiance are clamped, all counted; 1- and 2-channel images become grey (the second channel
// of grey+alpha is dropped); colour is read unassociated (alpha never darkens it); LDR 8/16-bit
// files (.png, .jpg) are decoded from sRGB to linear; images wider than kMaxHdriWidth are
// box-downsampled unless the caller keeps them whole.

#include <glm/glm.hpp>

#include <optional>
#include <string>
#include <vector>

namespace lookbench {

struct HdrImage {
    int width = 0;
    int height = 0;
    std::vector<glm::vec3> pixels; // width * height, row-major, row 0 = top of the file
    glm::vec3& at(int x, int y) { return pixels[size_t(y) * size_t(width) + size_t(x)]; }
    const glm::vec3& at(int x, int y) const { return pixels[size_t(y) * size_t(width) + size_t(x)]; }
};

// A width x height image whose pixel (x, y) (row 0 at the top) is pixel(x, y): generated skies, test
// patterns and resamplings.
template <class PixelFunction>
HdrImage makeHdrImage(int width, int height, PixelFunction&& pixel)
{
    HdrImage image;
    image.width = width;
    image.height = height;
    image.pixels.resize(size_t(width) * size_t(height));
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            image.at(x, y) = pixel(x, y);
    return image;
}

// Widest lat-long image kept as is; wider ones are downsampled by an integer box filter to at most
// this width (the environment cube is at most 1024 per face, which 4096 x 2048 already over-samples).
constexpr int kMaxHdriWidth = 8192;

// Largest radiance kept: values above it are clamped on load and counted. A sun seen directly in an
// unclipped HDRI is about 1e5 to 1e7 times its sky; a billion keeps every sum and squared error of
// the bake and the reports finite in 32-bit float (docs/hostile-inputs.md).
constexpr float kMaxHdriRadiance = 1e9f;

// Largest side of any image file read (beyond it a file is likely corrupt or hostile).
constexpr int kMaxImageSide = 32768;
// Most pixels an image file may claim: an HDRI (read a few rows at a time and reduced) up to
// 32768 x 16384; an image kept whole (a texture, the input of `tonemap`) up to 16384 x 16384. A header
// claiming more is refused before anything is allocated.
constexpr long long kMaxHdriPixels = 1LL << 29;
constexpr long long kMaxWholeImagePixels = 1LL << 28;

// "the image is 30000x30000 (900 million pixels), more than the 268 million ..." or "".
std::string checkImagePixels(long long width, long long height, long long limit, const char* what);

struct HdrLoadOptions {
    int maxWidth = kMaxHdriWidth; // wider images are box-downsampled; 0 keeps every pixel
    bool latLong = true;          // an environment: a note says when the aspect is not 2:1
};

struct HdrLoadReport {
    std::string path;
    int fileWidth = 0, fileHeight = 0, fileChannels = 0;
    std::string fileFormat;        // OIIO's format name, e.g. "openexr"
    bool decodedFromSrgb = false;  // an 8/16-bit integer file was treated as sRGB-encoded
    int downsampleFactor = 1;      // 1: kept as is
    long long nanCount = 0, infCount = 0, negativeCount = 0; // texels (channel values) set to 0
    long long clampedCount = 0;    // channel values above kMaxHdriRadiance, set to it
    float maxValue = 0.0f;         // largest channel value after sanitising
    std::vector<std::string> notes; // human-readable lines about what was changed
};

// Loads `path`. On failure returns nullopt and sets *error to "<path>: <reason>".
std::optional<HdrImage> loadHdri(const std::string& path, HdrLoadReport* report, std::string* error,
                                 const HdrLoadOptions& options = {});

// Replaces NaN, Inf and negative channel values by 0 and clamps values above kMaxHdriRadiance,
// counting them into *report.
void sanitiseImage(HdrImage& image, HdrLoadReport* report);

// sRGB transfer functions (IEC 61966-2-1).
float srgbToLinear(float encoded);
float linearToSrgb(float linear);

// Writes an RGB float OpenEXR (half when `half` is true), with string attributes as metadata.
// Atomic: written to a temporary file beside `path`, then renamed. Returns "" or "<path>: <reason>".
std::string writeExr(const std::string& path, int width, int height, const float* rgb, bool half = false,
                     const std::vector<std::pair<std::string, std::string>>& attributes = {});

} // namespace lookbench
