#include "gl/debug_output.h"

#include <epoxy/gl.h>

#include <cstdio>

namespace lookbench {
namespace {
[[maybe_unused]] void GLAPIENTRY printDebugMessage(GLenum, GLenum type, GLuint id, GLenum severity, GLsizei,
                                                   const GLchar* message, const void*)
{
    if (severity == GL_DEBUG_SEVERITY_NOTIFICATION)
        return;
    std::fprintf(stderr, "GL debug [%s, id %u]: %s\n",
                 type == GL_DEBUG_TYPE_ERROR ? "error" : (type == GL_DEBUG_TYPE_PERFORMANCE ? "performance" : "other"),
                 id, message);
}
} // namespace

void enableGlDebugOutput()
{
#ifdef LOOKBENCH_GL_DEBUG
    if (epoxy_gl_version() >= 43 || epoxy_has_gl_extension("GL_KHR_debug")) {
        glEnable(GL_DEBUG_OUTPUT);
        glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
        glDebugMessageCallback(printDebugMessage, nullptr);
    }
#endif
}

} // namespace lookbench
