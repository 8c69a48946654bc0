#pragma once
// An image export of any size up to kMaxExportSide, drawn tile by tile (render/tiled_render.h) so
// that neither the GPU's framebuffer limit nor a long frame blocks the caller: renderNextTile() does
// one tile and returns, so the editor can show progress and cancel between tiles, and the command
// line can print it. Needs the same current GL context for its whole life.
//
// Pipelines, per tile:
// - opaque, supersample 1: SceneRenderer::render() into a float target, as `lookbench render` always
//   did: the same picture (direct display or display pass) as the viewport.
// - supersample N or transparent: the scene-linear HDR frame at N x the tile's size, over a black
//   and (transparent only) a white solid background for alpha from coverage; box-reduced by N as
//   premultiplied RGBA in scene-linear light (the MSAA resolve's filter, extended); then the display
//   pass on the straight colour. The PNG stores straight (unassociated) alpha, as PNG defines it.

#include "render/scene_renderer.h"
#include "render/tiled_render.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace lookbench::render {

constexpr int kMaxExportSide = 8192;
constexpr int kMaxSupersample = 4;
// Render pixels per tile side: small enough that one tile of a 4K export on llvmpipe takes a
// fraction of a second (progress moves, cancel answers), large enough that per-tile overhead
// (environment bindings, the coverage split) stays small.
constexpr int kPreferredTileSide = 1024;

struct ExportSettings {
    int width = 0;
    int height = 0;
    int supersample = 1;      // N x N samples per output pixel, 1..kMaxSupersample
    bool transparent = false; // alpha from coverage, no sky (PNG RGBA, straight alpha)
    int tileSide = kPreferredTileSide; // render pixels; smaller for tests, capped by the GL limit
};

// "" or why `settings` cannot be exported ("the size 9000 x 10 is outside 1..8192").
std::string checkExportSettings(const ExportSettings& settings);

class TiledExport {
public:
    // The scene as the viewport shows it (a comparison is not tiled: one pane is exported).
    TiledExport(SceneRenderer& renderer, const SceneDescription& scene, const ExportSettings& settings);
    ~TiledExport();
    TiledExport(const TiledExport&) = delete;
    TiledExport& operator=(const TiledExport&) = delete;

    int tileCount() const { return int(m_tiles.size()); }
    int tilesDone() const { return m_next; }
    bool finished() const { return m_next >= tileCount() || !m_error.empty(); }
    // Renders the next tile into the image. Returns false when there is none left or one failed
    // (error() says why: a texture that did not load, a display setting the pass cannot prepare).
    bool renderNextTile();
    const std::string& error() const { return m_error; }

    int width() const { return m_settings.width; }
    int height() const { return m_settings.height; }
    int channels() const { return m_settings.transparent ? 4 : 3; }
    // 8-bit code values round(255 v), rows from the top, channels() per pixel.
    const std::vector<std::uint8_t>& pixels() const { return m_pixels; }
    // Writes the finished image as PNG (RGBA when transparent), atomically. "" or "<path>: <reason>".
    std::string writePng(const std::string& path) const;

private:
    void storeTile(const TileRect& tile, const std::vector<float>& rgb, const std::vector<float>* alpha);

    SceneRenderer& m_renderer;
    SceneDescription m_scene;
    ExportSettings m_settings;
    std::vector<TileRect> m_tiles;
    int m_next = 0;
    std::string m_error;
    std::vector<std::uint8_t> m_pixels;
};

// Writes 8-bit pixels (rows from the top, 3 or 4 channels) as PNG atomically.
std::string writePng8Channels(const std::string& path, int width, int height, int channels,
                              const std::uint8_t* pixels);

} // namespace lookbench::render
