#include "render/tiled_render.h"

#include "scene/camera.h"

#include <algorithm>
#include <cmath>

namespace lookbench::render {

std::vector<TileRect> planTiles(int width, int height, int maxSide)
{
    std::vector<TileRect> tiles;
    if (width <= 0 || height <= 0)
        return tiles;
    const int side = std::max(2, maxSide & ~1);
    for (int y = 0; y < height; y += side)
        for (int x = 0; x < width; x += side)
            tiles.push_back({x, y, std::min(side, width - x), std::min(side, height - y)});
    return tiles;
}

ViewWindow tileWindow(const TileRect& tile, int fullWidth, int fullHeight)
{
    const double w = std::max(fullWidth, 1), h = std::max(fullHeight, 1);
    ViewWindow v;
    v.ndcMin = {float(-1.0 + 2.0 * tile.x / w), float(1.0 - 2.0 * (tile.y + tile.height) / h)};
    v.ndcMax = {float(-1.0 + 2.0 * (tile.x + tile.width) / w), float(1.0 - 2.0 * tile.y / h)};
    v.fullAspect = float(w / h);
    return v;
}

ViewWindow subWindow(const ViewWindow& outer, const ViewWindow& inner)
{
    const glm::vec2 size = outer.ndcMax - outer.ndcMin;
    ViewWindow v;
    v.ndcMin = outer.ndcMin + (inner.ndcMin + 1.0f) * 0.5f * size;
    v.ndcMax = outer.ndcMin + (inner.ndcMax + 1.0f) * 0.5f * size;
    v.fullAspect = outer.fullAspect > 0.0f ? outer.fullAspect : inner.fullAspect;
    return v;
}

glm::mat4 viewWindowCrop(const ViewWindow& window)
{
    const glm::vec2 size = glm::max(window.ndcMax - window.ndcMin, glm::vec2(1e-12f));
    const glm::vec2 scale = 2.0f / size;
    const glm::vec2 centre = 0.5f * (window.ndcMin + window.ndcMax);
    glm::mat4 crop(1.0f);
    crop[0][0] = scale.x;
    crop[1][1] = scale.y;
    // x' = scale (x - centre w) in clip space: the translation sits in the w column.
    crop[3][0] = -centre.x * scale.x;
    crop[3][1] = -centre.y * scale.y;
    return crop;
}

glm::mat4 windowedProjection(const Camera& camera, const ViewWindow& window, int width, int height)
{
    if (window == ViewWindow{})
        return projectionMatrix(camera, float(width) / float(std::max(height, 1)));
    const float aspect = window.fullAspect > 0.0f ? window.fullAspect : float(width) / float(std::max(height, 1));
    return viewWindowCrop(window) * projectionMatrix(camera, aspect);
}

int outputTileSide(int glLimit, int preferredSide, int supersample)
{
    const int renderSide = std::max(2, std::min(glLimit, preferredSide));
    return std::max(2, (renderSide / std::max(supersample, 1)) & ~1);
}

std::vector<glm::vec4> boxReduce(const std::vector<glm::vec4>& pixels, int width, int height, int factor)
{
    if (factor <= 1)
        return pixels;
    const int ow = width / factor, oh = height / factor;
    std::vector<glm::vec4> out(size_t(ow) * size_t(oh), glm::vec4(0.0f));
    const float weight = 1.0f / float(factor * factor);
    for (int y = 0; y < oh; ++y)
        for (int x = 0; x < ow; ++x) {
            glm::vec4 sum(0.0f);
            for (int j = 0; j < factor; ++j)
                for (int i = 0; i < factor; ++i)
                    sum += pixels[size_t(y * factor + j) * size_t(width) + size_t(x * factor + i)];
            out[size_t(y) * size_t(ow) + size_t(x)] = sum * weight;
        }
    return out;
}

std::vector<glm::vec4> coverageFromBackgrounds(const std::vector<float>& overBlackRgb,
                                               const std::vector<float>& overWhiteRgb)
{
    const size_t n = std::min(overBlackRgb.size(), overWhiteRgb.size()) / 3;
    std::vector<glm::vec4> out(n);
    for (size_t i = 0; i < n; ++i) {
        const float* b = &overBlackRgb[i * 3];
        const float* w = &overWhiteRgb[i * 3];
        const float skyShare = ((w[0] - b[0]) + (w[1] - b[1]) + (w[2] - b[2])) / 3.0f;
        float alpha = std::isfinite(skyShare) ? std::clamp(1.0f - skyShare, 0.0f, 1.0f) : 1.0f;
        out[i] = glm::vec4(b[0], b[1], b[2], alpha);
    }
    return out;
}

glm::vec3 unpremultiply(const glm::vec4& premultiplied)
{
    if (!(premultiplied.a > 0.0f))
        return glm::vec3(0.0f);
    return glm::vec3(premultiplied) / premultiplied.a;
}

} // namespace lookbench::render
