#include "render/render_targets.h"

#include <algorithm>
#include <cstdio>
#include <optional>
#include <stdexcept>
#include <string>

namespace lookbench::render {
namespace {
// An incomplete target here means the GL could not allocate it: llvmpipe reports an 8192x8192
// 4-sample frame as INCOMPLETE_ATTACHMENT. Say so in the user's terms.
void checkComplete(GLuint fbo, const char* what, int width, int height, int samples)
{
    const GLenum status = glCheckNamedFramebufferStatus(fbo, GL_FRAMEBUFFER);
    if (status == GL_FRAMEBUFFER_COMPLETE)
        return;
    char text[256];
    std::snprintf(text, sizeof text,
                  "cannot allocate the %s frame of %dx%d at %d sample%s (framebuffer status 0x%04X): not enough "
                  "GPU memory for it; use fewer samples or a smaller size",
                  what, width, height, samples, samples == 1 ? "" : "s", unsigned(status));
    throw std::runtime_error(text);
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
    m_requestedSamples = -1; // set once every target is complete, so a failed size is tried again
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

    m_directFbo.reset();
    m_msaaFbo.reset();
    m_msaaColor.reset();
    m_msaaDepth.reset();
    m_resolveDepth.reset();
    if (m_samples > 1) {
        m_msaaColor = gl::createTexture(GL_TEXTURE_2D_MULTISAMPLE);
        glTextureStorage2DMultisample(m_msaaColor.id(), m_samples, GL_RGBA16F, width, height, GL_TRUE);
        // A texture rather than a renderbuffer so that clearSamples() can clear part of it.
        m_msaaDepth = gl::createTexture(GL_TEXTURE_2D_MULTISAMPLE);
        glTextureStorage2DMultisample(m_msaaDepth.id(), m_samples, GL_DEPTH_COMPONENT32F, width, height, GL_TRUE);
        m_msaaFbo = gl::createFramebuffer();
        glNamedFramebufferTexture(m_msaaFbo.id(), GL_COLOR_ATTACHMENT0, m_msaaColor.id(), 0);
        glNamedFramebufferTexture(m_msaaFbo.id(), GL_DEPTH_ATTACHMENT, m_msaaDepth.id(), 0);
        checkComplete(m_msaaFbo.id(), "multisampled", width, height, m_samples);
    } else {
        m_resolveDepth = gl::createRenderbuffer();
        glNamedRenderbufferStorage(m_resolveDepth.id(), GL_DEPTH_COMPONENT32F, width, height);
        glNamedFramebufferRenderbuffer(m_resolveFbo.id(), GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, m_resolveDepth.id());
    }
    checkComplete(m_resolveFbo.id(), "resolved", width, height, 1);
    m_requestedSamples = samples;
}

GLuint RenderTargets::directFramebuffer(const DisplayAttachment& colour)
{
    if (m_samples != 1)
        throw std::logic_error("render targets: a direct-display frame needs 1 sample");
    if (!m_directFbo) {
        m_directFbo = gl::createFramebuffer();
        glNamedFramebufferRenderbuffer(m_directFbo.id(), GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, m_resolveDepth.id());
    }
    if (colour.type == GL_RENDERBUFFER)
        glNamedFramebufferRenderbuffer(m_directFbo.id(), GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour.name);
    else
        glNamedFramebufferTexture(m_directFbo.id(), GL_COLOR_ATTACHMENT0, colour.name, colour.level);
    if (glCheckNamedFramebufferStatus(m_directFbo.id(), GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
        detachDirect();
        return 0;
    }
    return m_directFbo.id();
}

void RenderTargets::detachDirect()
{
    if (m_directFbo)
        glNamedFramebufferTexture(m_directFbo.id(), GL_COLOR_ATTACHMENT0, 0, 0);
}

void RenderTargets::resolve() const
{
    if (m_samples <= 1)
        return;
    glBlitNamedFramebuffer(m_msaaFbo.id(), m_resolveFbo.id(), 0, 0, m_width, m_height, 0, 0, m_width, m_height,
                           GL_COLOR_BUFFER_BIT, GL_NEAREST);
}

void RenderTargets::clearSamples(const PixelRect& rect, const glm::vec4& colour, float depth) const
{
    if (m_samples <= 1)
        throw std::logic_error("render targets: clearSamples() needs a multisampled target");
    if (rect.empty())
        return;
    const GLsizei w = rect.x1 - rect.x0, h = rect.y1 - rect.y0;
    glClearTexSubImage(m_msaaColor.id(), 0, rect.x0, rect.y0, 0, w, h, 1, GL_RGBA, GL_FLOAT, &colour.x);
    glClearTexSubImage(m_msaaDepth.id(), 0, rect.x0, rect.y0, 0, w, h, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &depth);
}

std::optional<DisplayAttachment> plainDisplayAttachment(GLuint framebuffer, int width, int height)
{
    if (framebuffer == 0 || !glIsFramebuffer(framebuffer))
        return std::nullopt;
    const auto get = [&](GLenum what) {
        GLint v = 0;
        glGetNamedFramebufferAttachmentParameteriv(framebuffer, GL_COLOR_ATTACHMENT0, what, &v);
        return v;
    };
    const GLint type = get(GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE);
    if (type != GL_TEXTURE && type != GL_RENDERBUFFER)
        return std::nullopt;
    DisplayAttachment a;
    a.type = GLenum(type);
    a.name = GLuint(get(GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME));
    GLint samples = 0, w = 0, h = 0;
    if (a.type == GL_TEXTURE) {
        a.level = get(GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LEVEL);
        GLint target = 0;
        glGetTextureParameteriv(a.name, GL_TEXTURE_TARGET, &target);
        if (target != GL_TEXTURE_2D || get(GL_FRAMEBUFFER_ATTACHMENT_LAYERED))
            return std::nullopt;
        glGetTextureLevelParameteriv(a.name, a.level, GL_TEXTURE_WIDTH, &w);
        glGetTextureLevelParameteriv(a.name, a.level, GL_TEXTURE_HEIGHT, &h);
    } else {
        glGetNamedRenderbufferParameteriv(a.name, GL_RENDERBUFFER_SAMPLES, &samples);
        glGetNamedRenderbufferParameteriv(a.name, GL_RENDERBUFFER_WIDTH, &w);
        glGetNamedRenderbufferParameteriv(a.name, GL_RENDERBUFFER_HEIGHT, &h);
    }
    const GLint alpha = get(GL_FRAMEBUFFER_ATTACHMENT_ALPHA_SIZE);
    const bool plain = get(GL_FRAMEBUFFER_ATTACHMENT_RED_SIZE) == 8 && get(GL_FRAMEBUFFER_ATTACHMENT_GREEN_SIZE) == 8 &&
                       get(GL_FRAMEBUFFER_ATTACHMENT_BLUE_SIZE) == 8 && (alpha == 8 || alpha == 0) &&
                       get(GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE) == GL_UNSIGNED_NORMALIZED &&
                       get(GL_FRAMEBUFFER_ATTACHMENT_COLOR_ENCODING) == GL_LINEAR;
    if (!plain || samples > 1 || w != width || h != height)
        return std::nullopt;
    return a;
}

} // namespace lookbench::render
