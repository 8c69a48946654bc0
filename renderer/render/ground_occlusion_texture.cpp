#include "render/ground_occlusion_texture.h"

#include "render/draw_list.h"
#include "render/gpu_uniforms.h"
#include "scene/transform.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace lookbench::render {
namespace {
// A matrix that puts every point outside the map (whose border is 0): no occlusion.
glm::mat4 outsideEverything()
{
    glm::mat4 m(0.0f);
    m[3] = glm::vec4(-1.0f, -1.0f, 0.0f, 1.0f);
    return m;
}

// The shown map's matrix for the model at `now`, when it was baked at `baked`: shifted by the model's
// move along the plane (the map of a model slid over the ground is the same map, shifted).
glm::mat4 carriedAlong(const GroundOcclusionMap& map, const GroundOcclusionInputs& baked, const GroundOcclusionInputs& now)
{
    if (!(baked.planeTransform == now.planeTransform))
        return map.uvFromWorld; // the ground itself moved: no better guess than where it was
    const glm::mat4 plane = toMatrix(now.planeTransform);
    const glm::vec3 n = glm::normalize(glm::mat3(glm::transpose(glm::inverse(plane))) * glm::vec3(0, 1, 0));
    glm::vec3 move = glm::vec3(toMatrix(now.modelTransform)[3] - toMatrix(baked.modelTransform)[3]);
    move -= n * glm::dot(move, n);
    if (!std::isfinite(move.x + move.y + move.z))
        return map.uvFromWorld;
    return map.uvFromWorld * glm::translate(glm::mat4(1.0f), -move);
}
} // namespace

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
    upload({}); // no map until one is baked
    m_bakes = 0;
}

void GroundOcclusionTexture::invalidate()
{
    m_job.forgetModel();
    m_requested.reset();
    m_cleared = true; // the stand-in goes up with the next frame (no GL here: setModel may have no context)
}

void GroundOcclusionTexture::update(std::shared_ptr<const ModelData> model, const GroundOcclusionInputs& inputs)
{
    if (m_cleared) {
        upload({});
        m_bakes = 0;
        m_cleared = false;
    }
    if (!m_requested || !(*m_requested == inputs)) {
        m_job.request(std::move(model), inputs);
        m_requested = inputs;
    }
    if (!m_background)
        m_job.wait();
    if (std::optional<GroundOcclusionJob::Result> baked = m_job.take())
        upload(std::move(*baked));
    if (m_shown && !m_map.empty())
        writeMatrix(*m_shown == inputs ? m_map.uvFromWorld : carriedAlong(m_map, *m_shown, inputs));
}

void GroundOcclusionTexture::upload(GroundOcclusionJob::Result result)
{
    m_map = std::move(result.map);
    m_shown = result.inputs.model ? std::optional(result.inputs) : std::nullopt;
    ++m_bakes;
    // No map: one texel of 0 and a matrix that puts every point outside it (the border is 0 too).
    const int size = m_map.empty() ? 1 : m_map.size;
    const float zero = 0.0f;
    m_texture = gl::createTexture(GL_TEXTURE_2D);
    glTextureStorage2D(m_texture.id(), 1, GL_R16F, size, size);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTextureSubImage2D(m_texture.id(), 0, 0, 0, size, size, GL_RED, GL_FLOAT,
                        m_map.empty() ? &zero : m_map.occlusion.data());
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    m_matrix = glm::mat4(std::nanf(""));
    writeMatrix(m_map.empty() ? outsideEverything() : m_map.uvFromWorld);
}

void GroundOcclusionTexture::writeMatrix(const glm::mat4& uvFromWorld)
{
    if (uvFromWorld == m_matrix)
        return;
    m_matrix = uvFromWorld;
    glNamedBufferSubData(m_uniforms.id(), 0, sizeof(glm::mat4), &m_matrix);
}

void GroundOcclusionTexture::bind() const
{
    glBindBufferBase(GL_UNIFORM_BUFFER, kModelOcclusionBinding, m_uniforms.id());
    glBindTextureUnit(kUnitGroundOcclusion, m_texture.id());
    glBindSampler(kUnitGroundOcclusion, m_sampler.id());
}

} // namespace lookbench::render
