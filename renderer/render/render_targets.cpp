#include "render/render_targets.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace lookbench::render {
namespace {
void checkComplete(GLuint fbo, const char* what)
{
    const GLenum status = glCheckNamedFramebufferStatus(fbo, GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE)
        throw std::runtime_error(std::string("render targets: ") + what + " framebuffer incomplete (status 0x" +
                                 std::to_string(status) + ")");
}
} // namespace

void RenderTargets::ensure(int width, int height, int samples)
{
    width = std::max(width, 1);
    height = std::max(height, 1);
    samples = std::max(samples, 1);
    if (width == m_width && height == m_height && samples == m_requestedSamples)
        return;
    GLint maxSamples = 1;
    glGetIntegerv(GL_MAX_SAMPLES, &maxSamples);
    m_requestedSamples = samples;
    m_samples = std::min(samples, std::max(maxSamples, 1));
    m_width = width;
    m_height = height;

    m_resolveColor = gl::createTexture(GL_TEXTURE_2D);
    glTextureStorage2D(m_resolveColor.id(), 1, GL_RGBA16F, width, height);
    glTextureParameteri(m_resolveColor.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTextureParameteri(m_resolveColor.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTextureParameteri(m_resolveColor.id(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTextureParameteri(m_resolveColor.id(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    m_resolveFbo = gl::createFramebuffer();
    glNamedFramebufferTexture(m_resolveFbo.id(), GL_COLOR_ATTACHMENT0, m_resolveColor.id(), 0);

    m_msaaFbo.reset();
    m_msaaColor.reset();
    m_msaaDepth.reset();
    m_resolveDepth.reset();
    if (m_samples > 1) {
        m_msaaColor = gl::createRenderbuffer();
        glNamedRenderbufferStorageMultisample(m_msaaColor.id(), m_samples, GL_RGBA16F, width, height);
        m_msaaDepth = gl::createRenderbuffer();
        glNamedRenderbufferStorageMultisample(m_msaaDepth.id(), m_samples, GL_DEPTH_COMPONENT32F, width, height);
        m_msaaFbo = gl::createFramebuffer();
        glNamedFramebufferRenderbuffer(m_msaaFbo.id(), GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, m_msaaColor.id());
        glNamedFramebufferRenderbuffer(m_msaaFbo.id(), GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, m_msaaDepth.id());
        checkComplete(m_msaaFbo.id(), "MSAA");
    } else {
        m_resolveDepth = gl::createRenderbuffer();
        glNamedRenderbufferStorage(m_resolveDepth.id(), GL_DEPTH_COMPONENT32F, width, height);
        glNamedFramebufferRenderbuffer(m_resolveFbo.id(), GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, m_resolveDepth.id());
    }
    checkComplete(m_resolveFbo.id(), "resolve");
}

void RenderTargets::resolve() const
{
    if (m_samples <= 1)
        return;
    glBlitNamedFramebuffer(m_msaaFbo.id(), m_resolveFbo.id(), 0, 0, m_width, m_height, 0, 0, m_width, m_height,
                           GL_COLOR_BUFFER_BIT, GL_NEAREST);
}

} // namespace lookbench::render
