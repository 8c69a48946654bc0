#pragma once
// A headless frame's target: an RGBA32F texture in a framebuffer, so the display pass's output is
// read back unquantised and rounded to 8 bits once, by whoever writes the file (`lookbench render`,
// thumbnails).

#include "gl/gl_objects.h"
#include "render/scene_renderer.h"

#include <vector>

namespace lookbench::render {

// What the current GL can allocate for a frame: samples (for colour, depth and renderbuffers alike)
// and the framebuffer's side in each direction.
struct FrameLimits {
    int maxSamples = 1;
    int maxWidth = 0;
    int maxHeight = 0;
};
FrameLimits currentFrameLimits();

class OffscreenFrame {
public:
    OffscreenFrame(int width, int height);
    RenderTarget target() const { return {m_framebuffer.id(), m_width, m_height}; }
    // The displayed picture, RGB, rows from the top.
    std::vector<float> readRgb() const;

private:
    int m_width, m_height;
    gl::Texture m_colour;
    gl::Framebuffer m_framebuffer;
};

} // namespace lookbench::render
