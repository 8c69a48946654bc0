#pragma once
// The headless renderer fixture: a shader library and a scene renderer of their own on the test's
// context (requireContext() in initTestCase), colour targets to draw into, and the frames read back.
// Each test makes its own HeadlessRenderer, so what it asks of the shader library (programs
// compiled, defines used) is about that test's frames alone.

#include "gl/gl_objects.h"
#include "gl/shader_library.h"
#include "render/scene_renderer.h"
#include "support/hdr_frame.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <memory>
#include <vector>

namespace lookbench::test {

// A colour texture of `format` in a framebuffer object: GL_RGBA8 is what the editor and the bench
// draw into; a float format keeps the display pass's values unrounded.
struct ColourTarget {
    int width = 0, height = 0;
    gl::Texture colour;
    gl::Framebuffer fbo;

    ColourTarget(int w, int h, GLenum format = GL_RGBA8);
    RenderTarget target() const { return RenderTarget{fbo.id(), width, height}; }
    void clear(const glm::vec4& value);
    // RGBA8 bytes, rows from the bottom as GL stores them (what glReadPixels gives).
    std::vector<std::uint8_t> bytes() const;
    // The same bytes with rows from the top, as an image file holds them.
    std::vector<std::uint8_t> bytesFromTop() const;
    // Float RGBA texels, rows from the bottom.
    std::vector<glm::vec4> texels() const;
};

// Renders `scene` into a fresh RGBA8 target of its own and returns the HDR result.
HdrFrame renderHdr(SceneRenderer& renderer, const SceneDescription& scene, int width, int height);

// A frame as shown and as rendered: the 8-bit display bytes the frame ended with (RGBA, rows from
// the top), the frame's stats, and its scene-linear HDR image, read afterwards.
struct DisplayFrame {
    std::vector<std::uint8_t> display;
    FrameStats stats;
    HdrFrame hdr;
};
DisplayFrame renderDisplay(SceneRenderer& renderer, const SceneDescription& scene, int width, int height);

class HeadlessRenderer {
public:
    explicit HeadlessRenderer(std::shared_ptr<const EnvironmentMaps> environment = nullptr);

    HdrFrame renderHdr(const SceneDescription& scene, int width, int height);
    DisplayFrame renderDisplay(const SceneDescription& scene, int width, int height);

    ShaderLibrary shaders;
    SceneRenderer renderer{shaders}; // declared after the library it compiles from, destroyed before it
};

} // namespace lookbench::test
