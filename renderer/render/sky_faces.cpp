#include "render/sky_faces.h"

namespace lookbench::render {
namespace {
// uSize's location, fixed by layout(location = 0) in shaders/scene/sky_faces.comp.glsl.
constexpr GLint kSizeLocation = 0;
} // namespace

std::size_t SkyFaces::bytesFor(int environmentSize)
{
    if (environmentSize < 1 || environmentSize > kMaxSkyFaceSize)
        return 0;
    const std::size_t edge = std::size_t(environmentSize) + 2;
    return edge * edge * 6 * 4 * sizeof(float);
}

GLuint SkyFaces::ensure(const EnvironmentMaps* environment, ShaderLibrary& shaders)
{
    if (!environment || !environment->valid())
        return 0;
    if (!m_stale)
        return m_faces.id();
    m_stale = false;
    m_faces.reset();
    const int n = environment->environmentSize;
    GLint format = 0;
    glGetTextureLevelParameteriv(environment->environment.id(), 0, GL_TEXTURE_INTERNAL_FORMAT, &format);
    if (bytesFor(n) == 0 || (format != GL_RGBA32F && format != GL_RGBA16F))
        return 0;
    m_faces = gl::createTexture(GL_TEXTURE_2D_ARRAY);
    glTextureStorage3D(m_faces.id(), 1, GL_RGBA32F, n + 2, n + 2, 6);
    // The image format of the read must be the cube's own.
    const GLuint program =
        shaders.compute("scene/sky_faces.comp.glsl", {{"CUBE_FORMAT", format == GL_RGBA32F ? "rgba32f" : "rgba16f"}});
    glUseProgram(program);
    glProgramUniform1i(program, kSizeLocation, n);
    glBindImageTexture(0, environment->environment.id(), 0, GL_TRUE, 0, GL_READ_ONLY, GLenum(format));
    glBindImageTexture(1, m_faces.id(), 0, GL_TRUE, 0, GL_WRITE_ONLY, GL_RGBA32F);
    const GLuint groups = GLuint(n + 2 + 7) / 8;
    glDispatchCompute(groups, groups, 6);
    glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT);
    glBindImageTexture(0, 0, 0, GL_FALSE, 0, GL_READ_ONLY, GL_RGBA32F);
    glBindImageTexture(1, 0, 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA32F);
    glUseProgram(0);
    return m_faces.id();
}

} // namespace lookbench::render
