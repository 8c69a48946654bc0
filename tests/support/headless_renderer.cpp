#include "support/headless_renderer.h"

#include <cstring>

namespace lookbench::test {

ColourTarget::ColourTarget(int w, int h, GLenum format)
    : width(w), height(h), colour(gl::createTexture(GL_TEXTURE_2D)), fbo(gl::createFramebuffer())
{
    glTextureStorage2D(colour.id(), 1, format, width, height);
    glNamedFramebufferTexture(fbo.id(), GL_COLOR_ATTACHMENT0, colour.id(), 0);
}

void ColourTarget::clear(const glm::vec4& value)
{
    glClearNamedFramebufferfv(fbo.id(), GL_COLOR, 0, &value[0]);
}

std::vector<std::uint8_t> ColourTarget::bytes() const
{
    std::vector<std::uint8_t> out(size_t(width) * size_t(height) * 4);
    // Tightly packed rows; the caller's pack alignment is put back.
    GLint alignment = 4;
    glGetIntegerv(GL_PACK_ALIGNMENT, &alignment);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glGetTextureImage(colour.id(), 0, GL_RGBA, GL_UNSIGNED_BYTE, GLsizei(out.size()), out.data());
    glPixelStorei(GL_PACK_ALIGNMENT, alignment);
    return out;
}

std::vector<std::uint8_t> ColourTarget::bytesFromTop() const
{
    const std::vector<std::uint8_t> gl = bytes();
    std::vector<std::uint8_t> out(gl.size());
    const size_t row = size_t(width) * 4;
    for (int y = 0; y < height; ++y)
        std::memcpy(out.data() + size_t(y) * row, gl.data() + size_t(height - 1 - y) * row, row);
    return out;
}

std::vector<glm::vec4> ColourTarget::texels() const
{
    std::vector<glm::vec4> pixels(size_t(width) * size_t(height));
    glFinish();
    glGetTextureImage(colour.id(), 0, GL_RGBA, GL_FLOAT, GLsizei(pixels.size() * sizeof(glm::vec4)), pixels.data());
    return pixels;
}

HdrFrame renderHdr(SceneRenderer& renderer, const SceneDescription& scene, int width, int height)
{
    const ColourTarget target(width, height);
    renderer.render(scene, target.target());
    HdrFrame f;
    f.rgb = renderer.readHdrPixels(&f.width, &f.height);
    return f;
}

DisplayFrame renderDisplay(SceneRenderer& renderer, const SceneDescription& scene, int width, int height)
{
    const ColourTarget target(width, height);
    renderer.render(scene, target.target());
    DisplayFrame f;
    f.stats = renderer.lastFrame();
    f.display = target.bytesFromTop(); // before the HDR read, which may render behind the caller's back
    f.hdr.rgb = renderer.readHdrPixels(&f.hdr.width, &f.hdr.height);
    return f;
}

HeadlessRenderer::HeadlessRenderer(std::shared_ptr<const EnvironmentMaps> environment)
{
    if (environment) // a renderer without one draws black sky and no image-based light
        renderer.setEnvironment(std::move(environment));
}

HdrFrame HeadlessRenderer::renderHdr(const SceneDescription& scene, int width, int height)
{
    return test::renderHdr(renderer, scene, width, height);
}

DisplayFrame HeadlessRenderer::renderDisplay(const SceneDescription& scene, int width, int height)
{
    return test::renderDisplay(renderer, scene, width, height);
}

} // namespace lookbench::test
