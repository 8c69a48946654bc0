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

glm::vec3 readTexel(GLuint texture, int x, int rowFromTop, int width, int height)
{
    if (texture == 0 || x < 0 || rowFromTop < 0 || x >= width || rowFromTop >= height)
        return glm::vec3(0.0f);
    float texel[4] = {};
    glGetTextureSubImage(texture, 0, x, height - 1 - rowFromTop, 0, 1, 1, 1, GL_RGBA, GL_FLOAT, sizeof(texel), texel);
    return {texel[0], texel[1], texel[2]};
}

void finishGpuWork()
{
    glFinish();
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
