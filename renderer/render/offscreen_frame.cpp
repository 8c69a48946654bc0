#include "render/offscreen_frame.h"

#include "gl/texture_readback.h"

#include <algorithm>

namespace lookbench::render {

FrameLimits currentFrameLimits()
{
    GLint maxSamples = 1, maxColourSamples = 1, maxDepthSamples = 1, maxWidth = 0, maxHeight = 0, maxTexture = 0;
    glGetIntegerv(GL_MAX_SAMPLES, &maxSamples);
    glGetIntegerv(GL_MAX_COLOR_TEXTURE_SAMPLES, &maxColourSamples);
    glGetIntegerv(GL_MAX_DEPTH_TEXTURE_SAMPLES, &maxDepthSamples);
    glGetIntegerv(GL_MAX_FRAMEBUFFER_WIDTH, &maxWidth);
    glGetIntegerv(GL_MAX_FRAMEBUFFER_HEIGHT, &maxHeight);
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxTexture);
    return {std::min({maxSamples, maxColourSamples, maxDepthSamples}), std::min(maxWidth, maxTexture),
            std::min(maxHeight, maxTexture)};
}

OffscreenFrame::OffscreenFrame(int width, int height)
    : m_width(width), m_height(height), m_colour(gl::createTexture(GL_TEXTURE_2D)),
      m_framebuffer(gl::createFramebuffer())
{
    glTextureStorage2D(m_colour.id(), 1, GL_RGBA32F, width, height);
    glNamedFramebufferTexture(m_framebuffer.id(), GL_COLOR_ATTACHMENT0, m_colour.id(), 0);
}

std::vector<float> OffscreenFrame::readRgb() const
{
    return gl::readRgbRowsFromTop(m_colour.id(), m_width, m_height);
}

} // namespace lookbench::render
