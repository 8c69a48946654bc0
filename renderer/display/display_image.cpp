#include "display/display_image.h"

#include "core/atomic_file.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <chrono>
#include <cmath>

namespace lookbench {

namespace {
std::optional<DisplayImage> renderWhole(DisplayPass& pass, const HdrImage& image, const std::vector<DisplayPane>& panes,
                                        std::string* error);

bool coversWholeImage(const std::vector<DisplayPane>& panes)
{
    return panes.size() == 1 && panes[0].x0 <= 0.0f && panes[0].x1 >= 1.0f && panes[0].y0 <= 0.0f &&
           panes[0].y1 >= 1.0f;
}
} // namespace

std::optional<DisplayImage> renderDisplayImage(DisplayPass& pass, const HdrImage& image,
                                               const std::vector<DisplayPane>& panes, std::string* error)
{
    GLint maxSize = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxSize);
    const int tile = std::min(int(maxSize), kMaxDisplayTile);
    if ((image.width <= tile && image.height <= tile) || !coversWholeImage(panes))
        return renderWhole(pass, image, panes, error);
    // One pane over the whole image is a per-pixel operation: tiles give the same pixels.
    DisplayImage out;
    out.width = image.width;
    out.height = image.height;
    out.rgb.resize(size_t(image.width) * size_t(image.height) * 3);
    for (int y0 = 0; y0 < image.height; y0 += tile)
        for (int x0 = 0; x0 < image.width; x0 += tile) {
            const int w = std::min(tile, image.width - x0), h = std::min(tile, image.height - y0);
            const HdrImage part = makeHdrImage(w, h, [&](int x, int y) { return image.at(x0 + x, y0 + y); });
            auto done = renderWhole(pass, part, panes, error);
            if (!done)
                return std::nullopt;
            for (int y = 0; y < h; ++y)
                std::copy_n(done->rgb.data() + size_t(y) * size_t(w) * 3, size_t(w) * 3,
                            out.rgb.data() + ((size_t(y0 + y) * size_t(image.width)) + size_t(x0)) * 3);
            out.wallMilliseconds += done->wallMilliseconds;
            out.timerQueryMilliseconds += done->timerQueryMilliseconds;
        }
    return out;
}

namespace {
std::optional<DisplayImage> renderWhole(DisplayPass& pass, const HdrImage& image, const std::vector<DisplayPane>& panes,
                                        std::string* error)
{
    auto fail = [&](const std::string& message) -> std::optional<DisplayImage> {
        if (error)
            *error = message;
        return std::nullopt;
    };
    if (image.width <= 0 || image.height <= 0 || image.pixels.size() != size_t(image.width) * size_t(image.height))
        return fail("empty or inconsistent image");
    for (const auto& pane : panes)
        if (std::string e = pass.prepare(pane.settings); !e.empty())
            return fail(e);

    GLint maxSize = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxSize);
    if (image.width > maxSize || image.height > maxSize)
        return fail("image " + std::to_string(image.width) + " x " + std::to_string(image.height) +
                    " exceeds the GL texture limit of " + std::to_string(maxSize));

    const size_t w = size_t(image.width), h = size_t(image.height);
    std::vector<float> texels(w * h * 4);
    for (size_t y = 0; y < h; ++y)
        for (size_t x = 0; x < w; ++x) {
            const glm::vec3& p = image.pixels[(h - 1 - y) * w + x]; // GL row 0 is the file's bottom row
            float* t = &texels[(y * w + x) * 4];
            t[0] = p.r, t[1] = p.g, t[2] = p.b, t[3] = 1.0f;
        }
    gl::Texture source = gl::createTexture(GL_TEXTURE_2D);
    glTextureStorage2D(source.id(), 1, GL_RGBA32F, image.width, image.height);
    glTextureSubImage2D(source.id(), 0, 0, 0, image.width, image.height, GL_RGBA, GL_FLOAT, texels.data());
    gl::Texture colour = gl::createTexture(GL_TEXTURE_2D);
    glTextureStorage2D(colour.id(), 1, GL_RGBA32F, image.width, image.height);
    gl::Framebuffer fbo = gl::createFramebuffer();
    glNamedFramebufferTexture(fbo.id(), GL_COLOR_ATTACHMENT0, colour.id(), 0);
    if (glCheckNamedFramebufferStatus(fbo.id(), GL_DRAW_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        return fail("the RGBA32F display target is incomplete on this GL");

    gl::GpuTimer timer;
    glFinish();
    const auto start = std::chrono::steady_clock::now();
    timer.begin();
    pass.drawPanes(source.id(), fbo.id(), image.width, image.height, panes);
    timer.end();
    glFinish();
    const auto stop = std::chrono::steady_clock::now();
    if (!pass.lastError().empty())
        return fail(pass.lastError());

    glGetTextureImage(colour.id(), 0, GL_RGBA, GL_FLOAT, GLsizei(texels.size() * sizeof(float)), texels.data());
    DisplayImage out;
    out.width = image.width;
    out.height = image.height;
    out.wallMilliseconds = std::chrono::duration<double, std::milli>(stop - start).count();
    out.timerQueryMilliseconds = timer.milliseconds();
    out.rgb.resize(w * h * 3);
    for (size_t y = 0; y < h; ++y)
        for (size_t x = 0; x < w; ++x)
            for (size_t c = 0; c < 3; ++c)
                out.rgb[(y * w + x) * 3 + c] = texels[((h - 1 - y) * w + x) * 4 + c];
    if (GLenum e = glGetError(); e != GL_NO_ERROR)
        return fail("GL error " + std::to_string(e) + " in the display pass");
    return out;
}
} // namespace

std::string writePng8(const std::string& path, int width, int height, const float* rgb)
{
    std::vector<unsigned char> bytes(size_t(width) * size_t(height) * 3);
    for (size_t i = 0; i < bytes.size(); ++i) {
        const float v = std::isnan(rgb[i]) ? 0.0f : std::clamp(rgb[i], 0.0f, 1.0f);
        bytes[i] = static_cast<unsigned char>(std::lround(v * 255.0f));
    }
    return replaceFileAtomically(path, [&](const std::filesystem::path& temp) -> std::string {
        auto out = OIIO::ImageOutput::create(temp.string());
        if (!out)
            return "cannot write PNG: " + OIIO::geterror();
        const OIIO::ImageSpec spec(width, height, 3, OIIO::TypeDesc::UINT8);
        if (!out->open(temp.string(), spec) || !out->write_image(OIIO::TypeDesc::UINT8, bytes.data()) || !out->close())
            return out->geterror();
        return {};
    });
}

} // namespace lookbench
