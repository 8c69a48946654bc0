#include "render/shadow_pass.h"

namespace lookbench::render {
namespace {
// Slope-scaled depth bias of the caster pass (glPolygonOffset): the factor grows with the depth
// slope (grazing light), the units cover the 24-bit rounding. With the receiver's normal offset
// (shadows.glsl) this keeps a grazing light free of acne (tests/renderer/test_point_shadows.cpp).
constexpr float kSlopeBias = 2.0f;
constexpr float kConstantBias = 4.0f;
} // namespace

void allocateShadowDepthMap(int size, GLuint depth, GLuint framebuffer, GLuint compare, GLuint raw)
{
    glTextureStorage2D(depth, 1, GL_DEPTH_COMPONENT24, size, size);
    glNamedFramebufferTexture(framebuffer, GL_DEPTH_ATTACHMENT, depth, 0);
    glNamedFramebufferDrawBuffer(framebuffer, GL_NONE);
    glNamedFramebufferReadBuffer(framebuffer, GL_NONE);
    // Outside the map is lit: the border is the far depth.
    const float border[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    for (GLuint s : {compare, raw}) {
        glSamplerParameteri(s, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
        glSamplerParameteri(s, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
        glSamplerParameterfv(s, GL_TEXTURE_BORDER_COLOR, border);
    }
    glSamplerParameteri(compare, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glSamplerParameteri(compare, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glSamplerParameteri(compare, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
    glSamplerParameteri(compare, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
    glSamplerParameteri(raw, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glSamplerParameteri(raw, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
}

ShadowPass::ShadowPass(ShaderLibrary& shaders)
    : m_shaders(shaders), m_depth(gl::createTexture(GL_TEXTURE_2D)), m_framebuffer(gl::createFramebuffer()),
      m_compare(gl::createSampler()), m_raw(gl::createSampler()), m_uniforms(gl::createBuffer())
{
    allocateShadowDepthMap(kMapSize, m_depth.id(), m_framebuffer.id(), m_compare.id(), m_raw.id());
    glNamedBufferData(m_uniforms.id(), sizeof(ShadowUniforms), nullptr, GL_DYNAMIC_DRAW);
}

int ShadowPass::render(const ShadowFrustum& frustum, float lightRadius,
                       const std::function<int(const ShadowDepthProgramFor&)>& drawCasters)
{
    const ShadowUniforms u = shadowUniforms(frustum, lightRadius, kMapSize);
    glNamedBufferSubData(m_uniforms.id(), 0, sizeof(u), &u);
    if (!frustum.valid)
        return 0;
    glBindFramebuffer(GL_FRAMEBUFFER, m_framebuffer.id());
    glViewport(0, 0, kMapSize, kMapSize);
    glDisable(GL_SCISSOR_TEST);
    glDepthMask(GL_TRUE);
    const float clearDepth = 1.0f;
    glClearNamedFramebufferfv(m_framebuffer.id(), GL_DEPTH, 0, &clearDepth);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDisable(GL_CULL_FACE); // open meshes (a quad, a leaf) cast from both faces
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(kSlopeBias, kConstantBias);
    glBindBufferBase(GL_UNIFORM_BUFFER, kShadowUniformBinding, m_uniforms.id());
    const int calls = drawCasters([this](unsigned variant) {
        return m_shaders.program({{GL_VERTEX_SHADER, "scene/shadow_depth.vert.glsl"},
                                  {GL_FRAGMENT_SHADER, "scene/shadow_depth.frag.glsl"}},
                                 shadowDepthDefines(variant));
    });
    glDisable(GL_POLYGON_OFFSET_FILL);
    glDisable(GL_CULL_FACE);
    return calls;
}

void ShadowPass::bind() const
{
    glBindBufferBase(GL_UNIFORM_BUFFER, kShadowUniformBinding, m_uniforms.id());
    glBindTextureUnit(kUnitShadowCompare, m_depth.id());
    glBindTextureUnit(kUnitShadowDepth, m_depth.id());
    glBindSampler(kUnitShadowCompare, m_compare.id());
    glBindSampler(kUnitShadowDepth, m_raw.id());
}

} // namespace lookbench::render
