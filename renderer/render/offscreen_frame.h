#pragma once
// A headless frame's target: an RGBA32F texture in a framebuffer, so the display pass's output is
// read back unquantised and rounded to 8 bits once, by whoever writes the file (`lookbench render`,
// thumbnails).

#include "gl/gl_objects.h"
#include "render/scene_renderer.h"

#include <glm/glm.hpp>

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

// One texel of a 2D RGBA float/half texture (the renderer's hdrTexture()), at column x and row
// `rowFromTop` of a texture `height` rows tall: a 1 x 1 read for the editor's pixel probe, never
// the whole frame. Zero outside the texture.
glm::vec3 readTexel(GLuint texture, int x, int rowFromTop, int width, int height);

// Waits until the GPU has finished the work queued so far: frame timings that mean "input to
// pixels" (the editor's interactive resolution, the bench's latency case) end here.
void finishGpuWork();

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
