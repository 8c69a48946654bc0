#pragma once
// Tiled rendering, the plain part (no GL): an image larger than the GPU's framebuffer limit, or
// supersampled past it, is drawn as tiles, each with its own off-centre frustum, the full view's
// projection followed by a crop that maps the tile's NDC rectangle onto [-1, 1]. Every pixel
// centre (and MSAA sample) lands where the untiled frame would put it, so the stitched tiles are
// the untiled image (tests/renderer/test_tiled_render.cpp checks both the maths and the pixels).
// Tiles start at even pixels: fragment derivatives come from 2 x 2 quads, which must line up with
// the untiled frame's for texture LODs to match.

#include "scene/scene_description.h"

#include <glm/glm.hpp>

#include <vector>

namespace lookbench {

// The part of the camera's view a frame shows: the whole view by default, or one tile of a larger
// image, as that tile's NDC rectangle in the full image and the full image's aspect. Set on the
// renderer for one frame at a time (SceneRenderer::setViewWindow), never saved with a look.
// In namespace lookbench (not render) so that scene_renderer.h can name it without bringing a
// `render` namespace into the code that includes it.
struct ViewWindow {
    glm::vec2 ndcMin{-1.0f};
    glm::vec2 ndcMax{1.0f};
    float fullAspect = 0.0f; // width / height of the full image; 0: the frame's own (no tiling)
    bool operator==(const ViewWindow&) const = default;
};

} // namespace lookbench

namespace lookbench::render {

// A rectangle of the output image in pixels, origin top-left (as image files store rows).
struct TileRect {
    int x = 0;
    int y = 0;
    int width = 0;
    int height = 0;
    bool operator==(const TileRect&) const = default;
};

// Tiles of at most maxSide x maxSide (rounded down to even, at least 2) covering width x height
// exactly once, row by row from the top-left. Empty for an empty image.
std::vector<TileRect> planTiles(int width, int height, int maxSide);

// The view window of `tile` within a fullWidth x fullHeight image (NDC y up, so the image's top row
// is ndc y = +1).
ViewWindow tileWindow(const TileRect& tile, int fullWidth, int fullHeight);

// `inner`, a window of a frame, within a frame that is itself the window `outer` of a larger view:
// the same pixels as one window of that view (the whole view's `outer` gives `inner` back).
ViewWindow subWindow(const ViewWindow& outer, const ViewWindow& inner);

// The clip-space crop taking the window's NDC rectangle to [-1, 1]^2 (z untouched): applied after
// the projection it makes the off-centre frustum of the window.
glm::mat4 viewWindowCrop(const ViewWindow& window);

// The projection a width x height frame of `camera` draws with: the camera's (at the full image's
// aspect when the window names one) followed by the window's crop.
glm::mat4 windowedProjection(const Camera& camera, const ViewWindow& window, int width, int height);

// Side of the tiles rendered for an output of that many pixels per side at `supersample`: the
// largest even side within both the GL limit and `preferredSide` (render pixels), divided by the
// supersampling factor (output pixels). At least 2.
int outputTileSide(int glLimit, int preferredSide, int supersample);

// Box reduction by an integer factor of premultiplied RGBA, rows in any order: output pixel (x, y)
// is the mean of the factor x factor block at (x * factor, y * factor). width and height must be
// multiples of factor.
std::vector<glm::vec4> boxReduce(const std::vector<glm::vec4>& pixels, int width, int height, int factor);

// Alpha from coverage by two renders of the same frame over black and over white backgrounds
// (scene-linear, before exposure): over black a pixel is a * C, over white a * C + (1 - a), so
// a = 1 - mean over RGB of (white - black), clamped to [0, 1]. Returns premultiplied RGBA (the
// black render's colour with that alpha).
std::vector<glm::vec4> coverageFromBackgrounds(const std::vector<float>& overBlackRgb,
                                               const std::vector<float>& overWhiteRgb);

// Straight colour from premultiplied (0 where alpha is 0): what a PNG's RGB holds.
glm::vec3 unpremultiply(const glm::vec4& premultiplied);

} // namespace lookbench::render
