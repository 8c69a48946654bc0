#pragma once
// The HDR targets of the forward pass: a multisampled RGBA16F colour + 32-bit float depth pair that
// is drawn into, and a single-sample RGBA16F texture it is resolved into (what the display pass and
// readHdrPixels read). With 1 sample the pass draws straight into the resolve texture.

#include "gl/gl_objects.h"

namespace lookbench::render {

class RenderTargets {
public:
    // Reallocates only when the size or the sample count changed. Samples are clamped to GL_MAX_SAMPLES.
    void ensure(int width, int height, int samples);

    GLuint drawFramebuffer() const { return m_samples > 1 ? m_msaaFbo.id() : m_resolveFbo.id(); }
    // Resolves the MSAA colour into the resolve texture (no-op with 1 sample).
    void resolve() const;

    GLuint resolvedTexture() const { return m_resolveColor.id(); }
    GLuint resolvedFramebuffer() const { return m_resolveFbo.id(); }
    int width() const { return m_width; }
    int height() const { return m_height; }
    int samples() const { return m_samples; }

private:
    int m_width = 0, m_height = 0, m_samples = 0, m_requestedSamples = -1;
    gl::Framebuffer m_msaaFbo, m_resolveFbo;
    gl::Renderbuffer m_msaaColor, m_msaaDepth, m_resolveDepth;
    gl::Texture m_resolveColor;
};

} // namespace lookbench::render
