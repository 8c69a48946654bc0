#pragma once
// An OpenGL 4.5 core context with no window and no display server, for the CLI, the benchmarks and the
// renderer's tests. It tries, in order: EGL on Mesa's surfaceless platform, EGL on a GPU device
// (EGL_EXT_platform_device, the NVIDIA route), then the default EGL display. Rendering goes to FBOs.

#include <memory>
#include <string>

namespace lookbench {

class HeadlessContext {
public:
    // Creates and makes current a GL 4.5 core context. On failure returns nullptr and fills *error
    // with every route tried and why it failed.
    static std::unique_ptr<HeadlessContext> create(std::string* error);
    ~HeadlessContext();
    HeadlessContext(const HeadlessContext&) = delete;
    HeadlessContext& operator=(const HeadlessContext&) = delete;

    void makeCurrent();
    // "EGL surfaceless", "EGL device" or "EGL default display".
    const std::string& route() const { return m_route; }
    // GL_RENDERER and GL_VERSION of the context, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
    std::string rendererName() const;
    std::string versionString() const;

private:
    HeadlessContext() = default;
    void* m_display = nullptr;  // EGLDisplay
    void* m_context = nullptr;  // EGLContext
    std::string m_route;
};

} // namespace lookbench
