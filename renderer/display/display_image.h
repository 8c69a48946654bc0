#pragma once
// Headless use of the display pass: an HdrImage in, its display image out (for `lookbench tonemap` and
// the editor's comparison export), plus the 8-bit PNG writer for such images.

#include "display/display_pass.h"
#include "image/hdr_image.h"

#include <optional>
#include <string>
#include <vector>

namespace lookbench {

struct DisplayImage {
    int width = 0;
    int height = 0;
    std::vector<float> rgb;      // width * height * 3, row 0 = TOP (as in files, like HdrImage)
    // The display pass alone: wall clock between glFinish() calls (llvmpipe's GL_TIME_ELAPSED returns
    // nonsense here, so the query value is kept only for GPUs whose queries work).
    double wallMilliseconds = 0.0;
    double timerQueryMilliseconds = 0.0;
};

// Widest or tallest piece of an image the display pass draws at once: a larger image with one pane
// over all of it goes through in tiles of this size (or the GL texture limit, if smaller).
constexpr int kMaxDisplayTile = 8192;

// Uploads `image` (RGBA32F, flipped to GL's bottom-left origin), runs pass.drawPanes() into an RGBA32F
// target of the same size and reads it back, in tiles when it is larger than kMaxDisplayTile. A current GL context is required. Returns nullopt and sets
// *error on a GL failure or an OCIO setting the pass cannot prepare.
std::optional<DisplayImage> renderDisplayImage(DisplayPass& pass, const HdrImage& image,
                                               const std::vector<DisplayPane>& panes, std::string* error);

// Writes packed RGB floats in [0, 1] (row 0 = top) as an 8-bit RGB PNG, code value round(255 v).
// Atomic (temporary file, then rename). Returns "" or "<path>: <reason>".
std::string writePng8(const std::string& path, int width, int height, const float* rgb);

} // namespace lookbench
