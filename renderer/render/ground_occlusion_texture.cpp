#include "render/ground_occlusion_texture.h"

#include "render/draw_list.h"
#include "render/gpu_uniforms.h"

#include <algorithm>

namespace lookbench::render {

bool drawsModelOcclusion(const DrawList& list)
{
    const auto reads = [](const DrawItem& d) { return d.key.has(ShaderFeature::UseModelOcclusion); };
    return std::any_of(list.opaque.begin(), list.opaque.end(), reads) ||
           std::any_of(list.blended.begin(), list.blended.end(), reads);
}

GroundOcclusionTexture::GroundOcclusionTexture()
{
    const GLuint s = m_sampler.id();
    glSamplerParameteri(s, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glSamplerParameteri(s, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glSamplerParameteri(s, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
    glSamplerParameteri(s, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
    const float border[4] = {0.0f, 0.0f, 0.0f, 0.0f};
    glSamplerParameterfv(s, GL_TEXTURE_BORDER_COLOR, border);
    glNamedBufferData(m_uniforms.id(), sizeof(glm::mat4), nullptr, GL_DYNAMIC_DRAW);
}

void GroundOcclusionTexture::update(const GroundOcclusionInputs& inputs)
{
    if (m_inputs && *m_inputs == inputs)
        return;
    m_map = m_baker.bake(inputs);
    m_inputs = inputs;
    ++m_bakes;
    // No map: one texel of 0 and a matrix that puts every point outside it (the border is 0 too).
    const int size = m_map.empty() ? 1 : m_map.size;
    const float zero = 0.0f;
    glm::mat4 uvFromWorld = m_map.uvFromWorld;
    if (m_map.empty()) {
        uvFromWorld = glm::mat4(0.0f);
        uvFromWorld[3] = glm::vec4(-1.0f, -1.0f, 0.0f, 1.0f);
    }
    m_texture = gl::createTexture(GL_TEXTURE_2D);
    glTextureStorage2D(m_texture.id(), 1, GL_R16F, size, size);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTextureSubImage2D(m_texture.id(), 0, 0, 0, size, size, GL_RED, GL_FLOAT,
                        m_map.empty() ? &zero : m_map.occlusion.data());
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glNamedBufferSubData(m_uniforms.id(), 0, sizeof(glm::mat4), &uvFromWorld);
}

void GroundOcclusionTexture::bind() const
{
    glBindBufferBase(GL_UNIFORM_BUFFER, kModelOcclusionBinding, m_uniforms.id());
    glBindTextureUnit(kUnitGroundOcclusion, m_texture.id());
    glBindSampler(kUnitGroundOcclusion, m_sampler.id());
}

} // namespace lookbench::render
