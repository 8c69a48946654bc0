#include "render/sky_pass.h"

#include "geometry/primitives.h"
#include "gl/full_screen_pass.h"
#include "render/gpu_uniforms.h"

namespace lookbench::render {
namespace {
bool usesIbl(const SkyFrame& f)
{
    return f.environment && f.environment->valid();
}
} // namespace

SkyPass::SkyPass(ProgramCache& programs) : m_programs(programs), m_cube(makeSkyboxCube())
{
    const GLuint s = m_sampler.id();
    glSamplerParameteri(s, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glSamplerParameteri(s, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glSamplerParameteri(s, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glSamplerParameteri(s, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glSamplerParameteri(s, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
}

GLuint SkyPass::program(const SkyFrame& frame, ProgramPass pass, int sampleCount)
{
    ProgramVariant v;
    v.pass = pass;
    v.features.set(ShaderFeature::UseIbl, usesIbl(frame));
    v.directDisplay = frame.directDisplay;
    v.resolveSamples = sampleCount;
    GLuint wanted = 0;
    for (BackgroundMode m :
         {BackgroundMode::Environment, BackgroundMode::BlurredEnvironment, BackgroundMode::SolidColor}) {
        v.background = m;
        const GLuint p = m_programs.get(v);
        if (m == frame.background)
            wanted = p;
    }
    return wanted;
}

void SkyPass::drawSkybox(const SkyFrame& frame)
{
    // The program set follows whether the environment has faces, not the mode, so that switching
    // the background mode still compiles nothing.
    const GLuint faces = usesIbl(frame) ? m_faces.ensure(frame.environment, m_programs.shaders()) : 0;
    const bool drawFaces = faces && frame.background == BackgroundMode::Environment;
    glDepthFunc(GL_LEQUAL);
    glDisable(GL_CULL_FACE);
    glUseProgram(program(frame, faces ? ProgramPass::SkyboxFaces : ProgramPass::Skybox));
    if (drawFaces) {
        glBindTextureUnit(kUnitEnvironment, faces);
        glBindVertexArray(m_emptyVao.id());
    }
    const auto draw = [&] {
        if (drawFaces)
            glDrawArrays(GL_TRIANGLES, 0, 36);
        else
            m_cube.draw();
    };
    glBindSampler(kUnitEnvironment, m_sampler.id());
    // Outside the coverage rectangle no surface drew: the sky needs no depth test there.
    frame.split.draw(draw, [&] {
        glDisable(GL_DEPTH_TEST);
        draw();
    });
    glEnable(GL_DEPTH_TEST);
    glBindSampler(kUnitEnvironment, 0);
    glDepthFunc(GL_LESS);
}

void SkyPass::resolve(const SkyFrame& frame, GLuint framebuffer, int width, int height, GLuint samples,
                      int sampleCount)
{
    gl::beginFullScreenPass(framebuffer, width, height);
    glDisable(GL_SCISSOR_TEST);
    glBindSampler(kUnitEnvironment, m_sampler.id());
    glBindImageTexture(0, samples, 0, GL_FALSE, 0, GL_READ_ONLY, GL_RGBA16F);
    glBindVertexArray(m_emptyVao.id());
    // Both programs now, even while the rectangle is the whole frame: a camera move that uncovers
    // sky must not compile one mid-drag.
    const GLuint resolveProgram = program(frame, ProgramPass::SkyResolve, sampleCount);
    const GLuint skyOnly = program(frame, ProgramPass::SkyOnly);
    frame.split.draw(
        [&] {
            glUseProgram(resolveProgram);
            glDrawArrays(GL_TRIANGLES, 0, 3);
        },
        [&] {
            glUseProgram(skyOnly);
            glDrawArrays(GL_TRIANGLES, 0, 3);
        });
    glBindImageTexture(0, 0, 0, GL_FALSE, 0, GL_READ_ONLY, GL_RGBA16F);
    glBindSampler(kUnitEnvironment, 0);
    glBindVertexArray(0);
    glUseProgram(0);
    glDepthMask(GL_TRUE);
}

} // namespace lookbench::render
