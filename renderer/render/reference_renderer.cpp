#include "render/reference_renderer.h"

#include "display/display_pass.h"
#include "gl/full_screen_pass.h"
#include "ibl/environment_maps.h"
#include "math/reference_environment_sampling.h"
#include "render/gpu_uniforms.h"
#include "render/model_rays_job.h"
#include "render/offscreen_frame.h"
#include "render/ray_scene.h"
#include "render/tiled_render.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstring>

namespace lookbench {
namespace {
constexpr GLuint kReferenceUniformBinding = 3; // shaders/reference/reference_uniforms.glsl
constexpr int kAccumulateGroup = 8;            // accumulate.comp.glsl local size
constexpr int kRmsGroup = 16;                  // difference_rms.comp.glsl local size
constexpr GLuint kEnvironmentCdfBinding = 1;   // environment_estimator.glsl
constexpr GLuint kRaySceneBinding = 4;          // scene_rays.glsl: ReferenceScene UBO
constexpr GLuint kBvhNodesBinding = 2;          // scene_rays.glsl: SSBOs
constexpr GLuint kBvhTrianglesBinding = 3;
constexpr GLint kAccumulateWeight = 0;         // uWeight's layout(location) in accumulate.comp.glsl
constexpr GLint kAccumulateOffset = 1;         // uMeanOffset's
constexpr int kMinBandRows = 8;                // a band of rows under frameBudgetMs, at least
constexpr int kFirstBandRows = 32;             // before a row's cost is known
constexpr GLint kDifferenceView = 0;           // uView's layout(location) in difference.frag.glsl

// std140 mirror of ReferenceUniforms.
struct ReferenceUniforms {
    glm::uvec4 reference{0u}; // frame seed, samples this frame, environment sampling face size
};
static_assert(sizeof(ReferenceUniforms) == 16);

// Each renderer draws its seeds from its own range, so two means of one scene (a test's converged
// reference and the run it judges) are independent.
std::atomic<std::uint32_t> g_seedRanges{0};

int groups(int size, int local) { return (size + local - 1) / local; }

// Display and comparison settings only re-run the display pass: they must not restart the mean.
SceneDescription frameContent(const SceneDescription& scene)
{
    SceneDescription s = scene;
    s.display = DisplaySettings{};
    s.compare = CompareView{};
    s.objects.shadowCatcher = false; // drawn as the ground (render()), so it restarts nothing
    return s;
}

std::vector<float> readRgbRowsFromTop(GLuint texture, int w, int h)
{
    if (!texture || w <= 0 || h <= 0)
        return {};
    std::vector<float> rgba(size_t(w) * size_t(h) * 4);
    glGetTextureImage(texture, 0, GL_RGBA, GL_FLOAT, GLsizei(rgba.size() * sizeof(float)), rgba.data());
    std::vector<float> out(size_t(w) * size_t(h) * 3);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const size_t src = (size_t(h - 1 - y) * size_t(w) + size_t(x)) * 4; // GL row 0 is the bottom
            const size_t dst = (size_t(y) * size_t(w) + size_t(x)) * 3;
            std::memcpy(&out[dst], &rgba[src], 3 * sizeof(float));
        }
    return out;
}
} // namespace

ReferenceRenderer::ReferenceRenderer(ShaderLibrary& shaders, SceneRenderer& renderer)
    : m_shaders(shaders), m_renderer(renderer), m_uniforms(gl::createBuffer()), m_partialSums(gl::createBuffer()),
      m_emptyVao(gl::createVertexArray())
{
    m_frameSeed = g_seedRanges.fetch_add(1) << 20;
    glNamedBufferData(m_uniforms.id(), sizeof(ReferenceUniforms), nullptr, GL_DYNAMIC_DRAW);
}

void ReferenceRenderer::uploadRayScene(const SceneDescription& scene)
{
    if (m_rayObjects && *m_rayObjects == scene.objects && m_rayGeneration == m_renderer.resourceGeneration())
        return;
    // The model's BVH (model space) is built and uploaded once per model shown; a move of an object
    // only re-writes the uniforms (the model's inverse transform among them).
    const auto model = m_renderer.model();
    const bool showsModel = model && scene.objects.showModel;
    if (showsModel && m_rayModel.lock() != model) {
        m_modelRays = render::buildModelRays(*model);
        m_rayModel = model;
        m_bvhStale = true;
        ++m_bvhBuilds;
    }
    const bool newBvh = !m_bvhNodes || m_bvhStale;
    m_bvhStale = false;
    const render::RayScene rays(scene, showsModel ? m_modelRays : nullptr);
    const render::RaySceneUniforms u = rays.uniforms();
    m_sceneUniforms = gl::createBuffer();
    glNamedBufferStorage(m_sceneUniforms.id(), sizeof(u), &u, 0);
    if (newBvh) {
        // An empty SSBO cannot be bound: one zero vec4 stands in (uSceneShapes.z = 0 never reads it).
        const auto upload = [](gl::Buffer& buffer, std::vector<glm::vec4> data) {
            if (data.empty())
                data.assign(1, glm::vec4(0.0f));
            buffer = gl::createBuffer();
            glNamedBufferStorage(buffer.id(), GLsizeiptr(data.size() * sizeof(glm::vec4)), data.data(), 0);
        };
        upload(m_bvhNodes, rays.packedNodes());
        upload(m_bvhTriangles, rays.packedTriangles());
    }
    m_rayObjects = scene.objects;
    m_rayGeneration = m_renderer.resourceGeneration();
}

void ReferenceRenderer::setBackgroundRays(std::function<void()> ready)
{
    m_raysReady = std::move(ready);
}

bool ReferenceRenderer::waitForModelRays(const SceneDescription& scene)
{
    const auto model = m_renderer.model();
    if (!m_raysReady || !model || !scene.objects.showModel || m_rayModel.lock() == model)
        return false;
    if (!m_raysJob || m_raysJob->model() != model.get())
        m_raysJob = std::make_unique<render::ModelRaysJob>(model, m_raysReady);
    if (!m_raysJob->finished())
        return true;
    m_modelRays = m_raysJob->rays(); // null if the build failed: the reference then traces no model
    m_rayModel = model;
    m_bvhStale = true;
    ++m_bvhBuilds;
    m_raysJob.reset();
    return false;
}

void ReferenceRenderer::bindRayScene() const
{
    glBindBufferBase(GL_UNIFORM_BUFFER, kRaySceneBinding, m_sceneUniforms.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kBvhNodesBinding, m_bvhNodes.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kBvhTrianglesBinding, m_bvhTriangles.id());
}

void ReferenceRenderer::buildEnvironmentSampling()
{
    std::vector<float> texels;
    int face = 1;
    const auto env = m_renderer.environment();
    if (env && env->valid()) {
        const GLuint cube = env->environment.id();
        GLint levels = 1, size = 1;
        glGetTextureParameteriv(cube, GL_TEXTURE_IMMUTABLE_LEVELS, &levels);
        glGetTextureLevelParameteriv(cube, 0, GL_TEXTURE_WIDTH, &size);
        int level = 0;
        while ((size >> level) > reference::kEnvironmentSamplingFace && level + 1 < levels)
            ++level;
        face = std::max(size >> level, 1);
        texels.resize(size_t(face) * size_t(face) * 6 * 4);
        glGetTextureImage(cube, level, GL_RGBA, GL_FLOAT, GLsizei(texels.size() * sizeof(float)), texels.data());
    } else {
        texels.assign(6 * 4, 0.0f); // no environment: the uniform floor alone
    }
    const reference::EnvironmentDistribution d = reference::buildEnvironmentDistribution(texels, face);
    m_environmentFace = face;
    m_environmentCdf = gl::createBuffer();
    glNamedBufferStorage(m_environmentCdf.id(), GLsizeiptr(d.cdf.size() * sizeof(float)), d.cdf.data(), 0);
    m_environmentDensity = gl::createTexture(GL_TEXTURE_CUBE_MAP);
    glTextureStorage2D(m_environmentDensity.id(), 1, GL_R32F, face, face);
    glTextureSubImage3D(m_environmentDensity.id(), 0, 0, 0, 0, face, face, 6, GL_RED, GL_FLOAT, d.areaDensity.data());
    // Nearest: the density of a direction is that of the texel it falls in, exactly what was sampled.
    glTextureParameteri(m_environmentDensity.id(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTextureParameteri(m_environmentDensity.id(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
}

ReferenceRenderer::~ReferenceRenderer() = default;

void ReferenceRenderer::setSettings(const ReferenceSettings& settings)
{
    m_settings = settings;
    m_settings.samplesPerFrame = std::max(settings.samplesPerFrame, 1);
    m_settings.maxSamplesPerPixel = std::max(settings.maxSamplesPerPixel, 1);
    m_stats.converged = m_stats.samplesPerPixel >= m_settings.maxSamplesPerPixel;
}

void ReferenceRenderer::reset()
{
    m_scene.reset();
    m_stats = {};
    m_passRow = 0;
}

bool ReferenceRenderer::sameFrameContent(const SceneDescription& scene, int width, int height) const
{
    return m_scene && width == m_width && height == m_height && m_generation == m_renderer.resourceGeneration() &&
           *m_scene == frameContent(scene);
}

bool ReferenceRenderer::wantsMoreFrames(const SceneDescription& scene, int width, int height) const
{
    if (m_raysJob && !m_raysJob->finished() && scene.objects.showModel && m_raysJob->model() == m_renderer.model().get())
        return false; // the build's end schedules the next frame
    return !sameFrameContent(scene, width, height) || m_stats.samplesPerPixel < m_settings.maxSamplesPerPixel;
}

void ReferenceRenderer::restart(const SceneDescription& scene, int width, int height)
{
    m_stats = {};
    m_passRow = 0;
    m_scene.reset(); // set again only once the restart went through (a throw leaves it restarting)
    if (m_generation != m_renderer.resourceGeneration() || !m_environmentCdf)
        buildEnvironmentSampling();
    uploadRayScene(scene);
    if (width != m_width || height != m_height || !m_mean) {
        m_width = width;
        m_height = height;
        m_mean = gl::createTexture(GL_TEXTURE_2D);
        glTextureStorage2D(m_mean.id(), 1, GL_RGBA32F, width, height);
        m_realtime = gl::createTexture(GL_TEXTURE_2D);
        glTextureStorage2D(m_realtime.id(), 1, GL_RGBA16F, width, height);
        for (GLuint t : {m_mean.id(), m_realtime.id()}) {
            glTextureParameteri(t, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
            glTextureParameteri(t, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
            glTextureParameteri(t, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
            glTextureParameteri(t, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        }
        const GLsizeiptr partials =
            GLsizeiptr(groups(width, kRmsGroup)) * groups(height, kRmsGroup) * GLsizeiptr(4 * sizeof(float));
        glNamedBufferData(m_partialSums.id(), partials, nullptr, GL_DYNAMIC_READ);
    }
    // The split-sum frame the difference is taken against: once per restart, it does not change.
    m_renderer.renderHdrOnly(scene, width, height, false);
    glCopyImageSubData(m_renderer.hdrTexture(), GL_TEXTURE_2D, 0, 0, 0, 0, m_realtime.id(), GL_TEXTURE_2D, 0, 0, 0,
                       0, width, height, 1);
    m_scene = frameContent(scene);
    m_generation = m_renderer.resourceGeneration();
}

void ReferenceRenderer::accumulateRows(const SceneDescription& scene, int rowFromTop, int rows, int samples)
{
    ReferenceUniforms u;
    u.reference = glm::uvec4(m_frameSeed++, std::uint32_t(samples), std::uint32_t(m_environmentFace), 0u);
    glNamedBufferSubData(m_uniforms.id(), 0, sizeof(u), &u);
    glBindBufferBase(GL_UNIFORM_BUFFER, kReferenceUniformBinding, m_uniforms.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kEnvironmentCdfBinding, m_environmentCdf.id());
    glBindTextureUnit(render::kUnitEnvironmentDensity, m_environmentDensity.id());
    bindRayScene();
    const bool whole = rowFromTop == 0 && rows == m_height;
    if (whole) {
        m_renderer.renderHdrOnly(scene, m_width, m_height, true);
    } else { // the band as a tile of the image (render/tiled_render.h): the same pixels, fewer of them
        const ViewWindow shown = m_renderer.viewWindow();
        m_renderer.setViewWindow(render::subWindow(shown, render::tileWindow({0, rowFromTop, m_width, rows}, m_width, m_height)));
        try {
            m_renderer.renderHdrOnly(scene, m_width, rows, true);
        } catch (...) {
            m_renderer.setViewWindow(shown);
            throw;
        }
        m_renderer.setViewWindow(shown);
    }

    const float weight = float(samples) / float(m_stats.samplesPerPixel + samples);
    blendIntoMean(m_renderer.hdrTexture(), weight, m_height - rowFromTop - rows, rows); // GL rows from the bottom
}

void ReferenceRenderer::blendIntoMean(GLuint frame, float weight, int meanRow, int rows)
{
    const GLuint program = m_shaders.compute("reference/accumulate.comp.glsl");
    glUseProgram(program);
    glProgramUniform1f(program, kAccumulateWeight, weight);
    glProgramUniform2i(program, kAccumulateOffset, 0, meanRow);
    glBindTextureUnit(0, frame);
    glBindImageTexture(0, m_mean.id(), 0, GL_FALSE, 0, GL_READ_WRITE, GL_RGBA32F);
    glDispatchCompute(GLuint(groups(m_width, kAccumulateGroup)), GLuint(groups(rows, kAccumulateGroup)), 1);
    glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_TEXTURE_UPDATE_BARRIER_BIT);
    glBindImageTexture(0, 0, 0, GL_FALSE, 0, GL_READ_WRITE, GL_RGBA32F);
    glUseProgram(0);
}

int ReferenceRenderer::bandRows() const
{
    if (m_settings.frameBudgetMs <= 0.0)
        return m_height;
    int rows = kFirstBandRows;
    if (m_msPerRow > 0.0) {
        // A power of two, so the band's targets keep their size while the cost drifts.
        const double fit = m_settings.frameBudgetMs / m_msPerRow;
        rows = kMinBandRows;
        while (rows * 2 <= fit && rows < m_height)
            rows *= 2;
    }
    return std::min(rows, m_height);
}

void ReferenceRenderer::measureDifference()
{
    const GLuint program = m_shaders.compute("reference/difference_rms.comp.glsl");
    glUseProgram(program);
    glBindTextureUnit(0, m_realtime.id());
    glBindTextureUnit(1, m_mean.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, m_partialSums.id());
    const int gx = groups(m_width, kRmsGroup), gy = groups(m_height, kRmsGroup);
    glDispatchCompute(GLuint(gx), GLuint(gy), 1);
    glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
    glUseProgram(0);
    std::vector<float> partial(size_t(gx) * size_t(gy) * 4);
    glGetNamedBufferSubData(m_partialSums.id(), 0, GLsizeiptr(partial.size() * sizeof(float)), partial.data());
    double sq = 0.0, rel = 0.0, coverage = 0.0;
    for (size_t i = 0; i < partial.size(); i += 4) {
        sq += partial[i];
        rel += partial[i + 1];
        coverage += partial[i + 2];
    }
    m_stats.objectPixels = coverage;
    m_stats.rmsDifference = coverage > 0.0 ? std::sqrt(sq / coverage) : 0.0;
    m_stats.rmsRelativeDifference = coverage > 0.0 ? std::sqrt(rel / coverage) : 0.0;
}

void ReferenceRenderer::render(const SceneDescription& asShown, const RenderTarget& target)
{
    // The reference draws the ground itself (render/shadow_catcher.h), and so does the real-time
    // frame it is compared with.
    SceneDescription scene = asShown;
    scene.objects.shadowCatcher = false;
    const int width = std::max(target.width, 1), height = std::max(target.height, 1);
    m_stats.buildingModelRays = waitForModelRays(scene);
    if (m_stats.buildingModelRays) { // the real-time frame until the model's BVH is ready
        if (target.width > 0 && target.height > 0)
            m_renderer.render(asShown, target);
        return;
    }
    const auto start = std::chrono::steady_clock::now();
    bool added = false;
    if (!sameFrameContent(scene, width, height)) {
        restart(scene, width, height);
        if (m_settings.frameBudgetMs > 0.0) // what a banded first pass shows where it has not been
            blendIntoMean(m_realtime.id(), 1.0f, 0, m_height);
        added = true; // the restart's real-time frame counts toward the run time
    }
    m_stats.lastRows = 0;
    if (m_stats.samplesPerPixel < m_settings.maxSamplesPerPixel) {
        if (m_passRow == 0)
            m_passSamples = std::min(m_settings.samplesPerFrame, m_settings.maxSamplesPerPixel - m_stats.samplesPerPixel);
        const int rows = bandRows();
        const auto bandStart = std::chrono::steady_clock::now();
        accumulateRows(scene, m_passRow, rows, m_passSamples);
        m_passRow += rows;
        m_stats.lastRows = rows;
        if (m_passRow >= m_height) {
            m_passRow = 0;
            m_stats.samplesPerPixel += m_passSamples;
            ++m_stats.frames;
            measureDifference(); // reads back a few floats: the frame is finished after this
        }
        m_stats.passProgress = double(m_passRow) / double(m_height);
        if (m_settings.frameBudgetMs > 0.0) {
            glFinish();
            const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - bandStart).count();
            const double perRow = ms / double(rows);
            m_msPerRow = m_msPerRow > 0.0 ? 0.5 * (m_msPerRow + perRow) : perRow;
        }
        added = true;
    }
    m_stats.converged = m_stats.samplesPerPixel >= m_settings.maxSamplesPerPixel;
    if (added) {
        glFinish();
        const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        m_stats.lastFrameMs = ms;
        m_stats.totalMs += ms;
    }
    if (target.width <= 0 || target.height <= 0)
        return;
    if (m_settings.view == ReferenceView::Difference)
        drawDifference(target);
    else
        m_renderer.displayPass().drawPanes(m_mean.id(), target.framebuffer, target.width, target.height,
                                           comparePanes(scene));
}

void ReferenceRenderer::drawDifference(const RenderTarget& target)
{
    const GLuint program = m_shaders.program({{GL_VERTEX_SHADER, "display/fullscreen.vert.glsl"},
                                              {GL_FRAGMENT_SHADER, "reference/difference.frag.glsl"}});
    gl::beginFullScreenPass(target.framebuffer, target.width, target.height);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_FRAMEBUFFER_SRGB); // the heat map's values are display code values already
    glUseProgram(program);
    glProgramUniform4f(program, kDifferenceView, m_settings.differenceRange, float(target.width), float(target.height),
                       0.0f);
    glBindTextureUnit(0, m_realtime.id());
    glBindTextureUnit(1, m_mean.id());
    glBindSampler(0, 0);
    glBindSampler(1, 0);
    glBindVertexArray(m_emptyVao.id());
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
    glUseProgram(0);
    glDepthMask(GL_TRUE);
}

std::vector<float> ReferenceRenderer::readReferencePixels(int* width, int* height) const
{
    if (width)
        *width = m_mean ? m_width : 0;
    if (height)
        *height = m_mean ? m_height : 0;
    return readRgbRowsFromTop(m_mean.id(), m_width, m_height);
}

glm::vec3 ReferenceRenderer::readReferenceTexel(int x, int rowFromTop) const
{
    return render::readTexel(m_mean.id(), x, rowFromTop, m_width, m_height);
}

std::vector<float> ReferenceRenderer::readRealtimePixels(int* width, int* height) const
{
    if (width)
        *width = m_realtime ? m_width : 0;
    if (height)
        *height = m_realtime ? m_height : 0;
    return readRgbRowsFromTop(m_realtime.id(), m_width, m_height);
}

} // namespace lookbench
