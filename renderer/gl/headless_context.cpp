#include "gl/headless_context.h"

#include "gl/debug_output.h"

#include <epoxy/egl.h>
#include <epoxy/gl.h>

#include <cstring>
#include <vector>

namespace lookbench {
namespace {

bool hasExtension(const char* list, const char* name)
{
    if (!list)
        return false;
    const size_t n = std::strlen(name);
    for (const char* p = list; (p = std::strstr(p, name)); p += n)
        if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0'))
            return true;
    return false;
}

std::string eglErrorName(EGLint e)
{
    switch (e) {
    case EGL_SUCCESS: return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED: return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ALLOC: return "EGL_BAD_ALLOC";
    case EGL_BAD_CONFIG: return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT: return "EGL_BAD_CONTEXT";
    case EGL_BAD_DISPLAY: return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH: return "EGL_BAD_MATCH";
    case EGL_BAD_PARAMETER: return "EGL_BAD_PARAMETER";
    default: return "EGL error 0x" + [&] { char b[16]; std::snprintf(b, sizeof b, "%x", e); return std::string(b); }();
    }
}

// Initialises EGL on `display` and creates a current 4.5 core context; returns "" or why it failed.
std::string tryDisplay(EGLDisplay display, EGLContext* outContext)
{
    if (display == EGL_NO_DISPLAY)
        return "no display";
    EGLint major = 0, minor = 0;
    if (!eglInitialize(display, &major, &minor))
        return "eglInitialize failed: " + eglErrorName(eglGetError());
    if (!eglBindAPI(EGL_OPENGL_API)) {
        eglTerminate(display);
        return "desktop OpenGL not offered by this EGL";
    }
    const EGLint configAttribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                                    EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_NONE};
    EGLConfig config = nullptr;
    EGLint count = 0;
    eglChooseConfig(display, configAttribs, &config, 1, &count);
    if (count == 0) {
        // Surfaceless displays may have configs without pbuffer support; any GL-renderable one will do.
        const EGLint anyGl[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
        eglChooseConfig(display, anyGl, &config, 1, &count);
    }
    const bool noConfig = hasExtension(eglQueryString(display, EGL_EXTENSIONS), "EGL_KHR_no_config_context");
    if (count == 0 && !noConfig) {
        eglTerminate(display);
        return "no EGL config renders desktop OpenGL";
    }
    std::vector<EGLint> contextAttribs = {EGL_CONTEXT_MAJOR_VERSION, 4, EGL_CONTEXT_MINOR_VERSION, 5,
                                          EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT};
#ifdef LOOKBENCH_GL_DEBUG
    contextAttribs.insert(contextAttribs.end(), {EGL_CONTEXT_OPENGL_DEBUG, EGL_TRUE});
#endif
    contextAttribs.push_back(EGL_NONE);
    EGLContext context = eglCreateContext(display, count ? config : EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT,
                                          contextAttribs.data());
    if (context == EGL_NO_CONTEXT) {
        const std::string why = "no OpenGL 4.5 core context: " + eglErrorName(eglGetError());
        eglTerminate(display);
        return why;
    }
    if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) {
        const std::string why = "surfaceless eglMakeCurrent failed: " + eglErrorName(eglGetError());
        eglDestroyContext(display, context);
        eglTerminate(display);
        return why;
    }
    if (epoxy_gl_version() < 45) {
        eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        eglDestroyContext(display, context);
        eglTerminate(display);
        return "context is older than OpenGL 4.5";
    }
    *outContext = context;
    return {};
}

} // namespace

std::unique_ptr<HeadlessContext> HeadlessContext::create(std::string* error)
{
    std::string tried;
    auto attempt = [&](const char* route, EGLDisplay display) -> std::unique_ptr<HeadlessContext> {
        EGLContext context = EGL_NO_CONTEXT;
        const std::string why = tryDisplay(display, &context);
        if (!why.empty()) {
            tried += std::string("\n  ") + route + ": " + why;
            return nullptr;
        }
        std::unique_ptr<HeadlessContext> result(new HeadlessContext);
        result->m_display = display;
        result->m_context = context;
        result->m_route = route;
        enableGlDebugOutput();
        return result;
    };

    const char* clientExtensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    const bool platformBase = hasExtension(clientExtensions, "EGL_EXT_platform_base");
    if (platformBase && hasExtension(clientExtensions, "EGL_MESA_platform_surfaceless")) {
        if (auto c = attempt("EGL surfaceless",
                             eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr)))
            return c;
    } else {
        tried += "\n  EGL surfaceless: EGL_MESA_platform_surfaceless not offered";
    }
    if (platformBase && hasExtension(clientExtensions, "EGL_EXT_platform_device")) {
        EGLDeviceEXT devices[16];
        EGLint count = 0;
        eglQueryDevicesEXT(16, devices, &count);
        for (EGLint i = 0; i < count; ++i)
            if (auto c = attempt("EGL device", eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr)))
                return c;
        if (count == 0)
            tried += "\n  EGL device: no devices";
    }
    if (auto c = attempt("EGL default display", eglGetDisplay(EGL_DEFAULT_DISPLAY)))
        return c;
    if (error)
        *error = "no usable OpenGL 4.5 core context (tried:" + tried + ")";
    return nullptr;
}

HeadlessContext::~HeadlessContext()
{
    auto display = static_cast<EGLDisplay>(m_display);
    eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(display, static_cast<EGLContext>(m_context));
    eglTerminate(display);
}

void HeadlessContext::makeCurrent()
{
    eglMakeCurrent(static_cast<EGLDisplay>(m_display), EGL_NO_SURFACE, EGL_NO_SURFACE,
                   static_cast<EGLContext>(m_context));
}

std::string HeadlessContext::rendererName() const
{
    return reinterpret_cast<const char*>(glGetString(GL_RENDERER));
}

std::string HeadlessContext::versionString() const
{
    return reinterpret_cast<const char*>(glGetString(GL_VERSION));
}

} // namespace lookbench
