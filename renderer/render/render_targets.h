#pragma once
// The HDR targets of the forward pass: a multisampled RGBA16F colour texture + 32-bit float depth
// pair that is drawn into, and a single-sample RGBA16F texture it is resolved into (what readHdrPixels
// and the display pass read; SceneRenderer's own resolve composites the sky, resolve() below is the
// plain blit). With 1 sample the pass draws straight into the resolve texture. A frame with
// the display folded into its shaders (SceneRenderer's direct display, 1 sample only) draws into the
// caller's own colour buffer instead, attached for that frame next to the 1-sample depth buffer.

#include "gl/gl_objects.h"
#include "scene/screen_bounds.h"

#include <glm/glm.hpp>

#include <optional>

namespace lookbench::render {

class RenderTargets {
public:
    // Reallocates only when the size or the sample count changed. Samples are clamped to GL_MAX_SAMPLES.
    void ensure(int width, int height, int samples);

    GLuint drawFramebuffer() const { return m_samples > 1 ? m_msaaFbo.id() : m_resolveFbo.id(); }
    // Resolves the MSAA colour into the resolve texture (no-op with 1 sample).
    void resolve() const;
    // Clears the multisampled colour and depth inside `rect` only, every sample of each pixel
    // (glClearTexSubImage: llvmpipe turns a scissored glClear into a drawn quad, slower than a full
    // clear; measured: docs/performance.md). Needs more than 1 sample.
    void clearSamples(const PixelRect& rect, const glm::vec4& colour, float depth) const;

    GLuint resolvedTexture() const { return m_resolveColor.id(); }
    // The multisampled colour (GL_TEXTURE_2D_MULTISAMPLE, RGBA16F); 0 with 1 sample.
    GLuint multisampleTexture() const { return m_msaaColor.id(); }
    // The framebuffer of a direct-display frame: `colour` (see plainDisplayAttachment()) with the 1-sample
    // depth buffer, or 0 if GL does not accept the pair. Attached anew each frame, because a caller's
    // texture may be deleted and its name reused between frames; detachDirect() lets go of it.
    GLuint directFramebuffer(const struct DisplayAttachment& colour);
    void detachDirect();
    GLuint resolvedFramebuffer() const { return m_resolveFbo.id(); }
    int width() const { return m_width; }
    int height() const { return m_height; }
    int samples() const { return m_samples; }

private:
    int m_width = 0, m_height = 0, m_samples = 0, m_requestedSamples = -1;
    gl::Framebuffer m_msaaFbo, m_resolveFbo;
    gl::Renderbuffer m_resolveDepth;
    gl::Texture m_msaaColor, m_msaaDepth;
    gl::Texture m_resolveColor;
    gl::Framebuffer m_directFbo;
};

// The colour buffer of a caller's framebuffer object, as a direct-display frame attaches it.
struct DisplayAttachment {
    GLenum type = GL_NONE; // GL_TEXTURE (level `level` of a 2D texture) or GL_RENDERBUFFER
    GLuint name = 0;
    GLint level = 0;
};
// The colour attachment 0 of `framebuffer` if a direct-display frame can draw into it and get the
// bytes the display pass would have written: a framebuffer object (0 never qualifies), one sample,
// 8-bit UNORM channels with linear encoding (the display pass encodes sRGB itself), a 2D texture
// level or a renderbuffer of exactly width x height. Otherwise nothing.
std::optional<DisplayAttachment> plainDisplayAttachment(GLuint framebuffer, int width, int height);

} // namespace lookbench::render
