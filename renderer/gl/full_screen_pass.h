#pragma once
// The fixed-function state of a full-screen triangle pass (display/fullscreen.vert.glsl, no vertex
// data): into `framebuffer` over its whole width x height, no depth test or depth writes, no
// blending or culling, every channel written. The display pass, the MSAA resolve and the reference
// difference view draw this way; the scissor test is the caller's (the display pass clips its panes
// with it), and the forward pass turns depth writes back on for itself.

#include <epoxy/gl.h>

namespace lookbench::gl {

inline void beginFullScreenPass(GLuint framebuffer, int width, int height)
{
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer);
    glViewport(0, 0, width, height);
    glDisable(GL_DEPTH_TEST);
    glDepthMask(GL_FALSE);
    glDisable(GL_BLEND);
    glDisable(GL_CULL_FACE);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
}

} // namespace lookbench::gl
