#include "render/tiled_export.h"

#include "core/atomic_file.h"
#include "display/display_image.h"
#include "render/offscreen_frame.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>

namespace lookbench::render {
namespace {

std::uint8_t codeValue(float v)
{
    return std::uint8_t(std::lround((std::isnan(v) ? 0.0f : std::clamp(v, 0.0f, 1.0f)) * 255.0f));
}

std::vector<glm::vec4> opaque(const std::vector<float>& rgb)
{
    std::vector<glm::vec4> out(rgb.size() / 3);
    for (size_t i = 0; i < out.size(); ++i)
        out[i] = glm::vec4(rgb[i * 3], rgb[i * 3 + 1], rgb[i * 3 + 2], 1.0f);
    return out;
}

} // namespace

std::string checkExportSettings(const ExportSettings& s)
{
    if (s.width < 1 || s.height < 1 || s.width > kMaxExportSide || s.height > kMaxExportSide)
        return "the size " + std::to_string(s.width) + " x " + std::to_string(s.height) + " is outside 1.." +
               std::to_string(kMaxExportSide);
    if (s.supersample < 1 || s.supersample > kMaxSupersample)
        return "supersampling " + std::to_string(s.supersample) + " is outside 1.." + std::to_string(kMaxSupersample);
    if (s.tileSide < 2)
        return "the tile side " + std::to_string(s.tileSide) + " is below 2";
    return {};
}

TiledExport::TiledExport(SceneRenderer& renderer, const SceneDescription& scene, const ExportSettings& settings)
    : m_renderer(renderer), m_scene(scene), m_settings(settings)
{
    m_error = checkExportSettings(settings);
    if (!m_error.empty())
        return;
    m_scene.compare.mode = CompareView::Mode::Off;
    const FrameLimits limits = currentFrameLimits();
    const int glLimit = std::min(limits.maxWidth, limits.maxHeight);
    if (m_scene.options.msaaSamples > limits.maxSamples) {
        m_error = "MSAA " + std::to_string(m_scene.options.msaaSamples) + " samples: this GL allows at most " +
                  std::to_string(limits.maxSamples);
        return;
    }
    m_tiles = planTiles(settings.width, settings.height,
                        outputTileSide(glLimit, settings.tileSide, settings.supersample));
    m_pixels.assign(size_t(settings.width) * size_t(settings.height) * size_t(channels()), 0);
}

TiledExport::~TiledExport() = default;

bool TiledExport::renderNextTile()
{
    if (finished())
        return false;
    const TileRect tile = m_tiles[size_t(m_next)];
    SceneDescription scene = m_scene;
    m_renderer.setViewWindow(tileWindow(tile, m_settings.width, m_settings.height));
    // Whatever happens to this tile, the renderer's next frame (the viewport's) is whole again.
    struct WholeViewAfter {
        SceneRenderer& renderer;
        ~WholeViewAfter() { renderer.setViewWindow(ViewWindow{}); }
    } wholeViewAfter{m_renderer};
    const int n = m_settings.supersample;
    try {
        if (n == 1 && !m_settings.transparent) {
            OffscreenFrame frame(tile.width, tile.height);
            m_renderer.render(scene, frame.target());
            if (auto errors = m_renderer.takeTextureErrors(); !errors.empty()) {
                m_error = errors.front();
                return false;
            }
            storeTile(tile, frame.readRgb(), nullptr);
        } else {
            const int rw = tile.width * n, rh = tile.height * n;
            if (m_settings.transparent) {
                scene.environment.background = BackgroundMode::SolidColor;
                scene.environment.backgroundColor = glm::vec3(0.0f);
            }
            m_renderer.renderHdrOnly(scene, rw, rh, false);
            std::vector<glm::vec4> samples;
            const std::vector<float> overBlack = m_renderer.readHdrPixels(nullptr, nullptr);
            if (m_settings.transparent) {
                scene.environment.backgroundColor = glm::vec3(1.0f);
                m_renderer.renderHdrOnly(scene, rw, rh, false);
                samples = coverageFromBackgrounds(overBlack, m_renderer.readHdrPixels(nullptr, nullptr));
            } else {
                samples = opaque(overBlack);
            }
            if (auto errors = m_renderer.takeTextureErrors(); !errors.empty()) {
                m_error = errors.front();
                return false;
            }
            const std::vector<glm::vec4> reduced = boxReduce(samples, rw, rh, n);
            HdrImage straight;
            straight.width = tile.width;
            straight.height = tile.height;
            straight.pixels.resize(reduced.size());
            std::vector<float> alpha(reduced.size());
            for (size_t i = 0; i < reduced.size(); ++i) {
                straight.pixels[i] = unpremultiply(reduced[i]);
                alpha[i] = reduced[i].a;
            }
            const std::vector<DisplayPane> pane = {DisplayPane{0.0f, 1.0f, 0.0f, 1.0f, scene.display}};
            std::string error;
            auto shown = renderDisplayImage(m_renderer.displayPass(), straight, pane, &error);
            if (!shown) {
                m_error = "display: " + error;
                return false;
            }
            storeTile(tile, shown->rgb, m_settings.transparent ? &alpha : nullptr);
        }
    } catch (const std::exception& e) {
        m_error = e.what();
        return false;
    }
    ++m_next;
    return true;
}

void TiledExport::storeTile(const TileRect& tile, const std::vector<float>& rgb, const std::vector<float>* alpha)
{
    const size_t c = size_t(channels());
    for (int y = 0; y < tile.height; ++y)
        for (int x = 0; x < tile.width; ++x) {
            const size_t from = size_t(y) * size_t(tile.width) + size_t(x);
            std::uint8_t* to = &m_pixels[(size_t(tile.y + y) * size_t(m_settings.width) + size_t(tile.x + x)) * c];
            for (size_t k = 0; k < 3; ++k)
                to[k] = codeValue(rgb[from * 3 + k]);
            if (alpha) {
                to[3] = codeValue((*alpha)[from]);
                if (to[3] == 0)
                    to[0] = to[1] = to[2] = 0; // nothing there: no colour to keep
            }
        }
}

std::string TiledExport::writePng(const std::string& path) const
{
    if (!m_error.empty())
        return path + ": " + m_error;
    if (m_next < tileCount())
        return path + ": the export is not finished (" + std::to_string(m_next) + " of " +
               std::to_string(tileCount()) + " tiles)";
    return writePng8Channels(path, m_settings.width, m_settings.height, channels(), m_pixels.data());
}

std::string writePng8Channels(const std::string& path, int width, int height, int channels, const std::uint8_t* pixels)
{
    return replaceFileAtomically(path, [&](const std::filesystem::path& temp) -> std::string {
        auto out = OIIO::ImageOutput::create(temp.string());
        if (!out)
            return "cannot write PNG: " + OIIO::geterror();
        OIIO::ImageSpec spec(width, height, channels, OIIO::TypeDesc::UINT8);
        if (channels == 4)
            spec.alpha_channel = 3;
        // Straight alpha as PNG defines it: OIIO must not unpremultiply what is not premultiplied.
        spec.attribute("oiio:UnassociatedAlpha", 1);
        if (!out->open(temp.string(), spec) || !out->write_image(OIIO::TypeDesc::UINT8, pixels) || !out->close())
            return out->geterror();
        return {};
    });
}

} // namespace lookbench::render
