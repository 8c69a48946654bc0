#include "render/sun_shadow_pass.h"

#include "render/shadow_pass.h"

namespace lookbench::render {
namespace {
// The point light's bias (render/shadow_pass.cpp): slope factor for grazing light, units for rounding.
constexpr float kSlopeBias = 2.0f;
constexpr float kConstantBias = 4.0f;
} // namespace

SunShadowPass::SunShadowPass(ShaderLibrary& shaders) : m_shaders(shaders), m_uniforms(gl::createBuffer())
{
    glNamedBufferData(m_uniforms.id(), sizeof(SunUniforms), nullptr, GL_DYNAMIC_DRAW);
}

void SunShadowPass::ensureMap()
{
    if (m_depth)
        return;
    m_depth = gl::createTexture(GL_TEXTURE_2D);
    m_framebuffer = gl::createFramebuffer();
    m_compare = gl::createSampler();
    m_raw = gl::createSampler();
    allocateShadowDepthMap(kMapSize, m_depth.id(), m_framebuffer.id(), m_compare.id(), m_raw.id());
}

int SunShadowPass::prepare(const SunLight& sun, const SceneDescription& scene, bool shadows,
                           const SunShadowFrustum& frustum,
                           const std::function<int(const ShadowDepthProgramFor&)>& drawCasters)
{
    const SunUniforms u = makeSunUniforms(sun, scene, shadows ? frustum : SunShadowFrustum{}, kMapSize);
    glNamedBufferSubData(m_uniforms.id(), 0, sizeof(u), &u);
    if (!shadows || !frustum.valid)
        return 0;
    ensureMap();
    glBindFramebuffer(GL_FRAMEBUFFER, m_framebuffer.id());
    glViewport(0, 0, kMapSize, kMapSize);
    glDisable(GL_SCISSOR_TEST);
    glDepthMask(GL_TRUE);
    const float clearDepth = 1.0f;
    glClearNamedFramebufferfv(m_framebuffer.id(), GL_DEPTH, 0, &clearDepth);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDisable(GL_CULL_FACE); // open meshes cast from both faces
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(kSlopeBias, kConstantBias);
    glBindBufferBase(GL_UNIFORM_BUFFER, kSunUniformBinding, m_uniforms.id());
    const int calls = drawCasters([this](unsigned variant) {
        return m_shaders.program({{GL_VERTEX_SHADER, "scene/sun_shadow_depth.vert.glsl"},
                                  {GL_FRAGMENT_SHADER, "scene/shadow_depth.frag.glsl"}},
                                 shadowDepthDefines(variant));
    });
    glDisable(GL_POLYGON_OFFSET_FILL);
    return calls;
}

void SunShadowPass::bind(bool shadows) const
{
    glBindBufferBase(GL_UNIFORM_BUFFER, kSunUniformBinding, m_uniforms.id());
    if (!shadows || !m_depth)
        return;
    glBindTextureUnit(kUnitSunShadowCompare, m_depth.id());
    glBindTextureUnit(kUnitSunShadowDepth, m_depth.id());
    glBindSampler(kUnitSunShadowCompare, m_compare.id());
    glBindSampler(kUnitSunShadowDepth, m_raw.id());
}

void SunShadowPass::unbind(bool shadows)
{
    if (!shadows)
        return;
    glBindSampler(kUnitSunShadowCompare, 0);
    glBindSampler(kUnitSunShadowDepth, 0);
}

} // namespace lookbench::render
