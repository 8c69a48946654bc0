#pragma once
// The viewport's reference mode (issue 7): the same scene (geometry, camera, materials with every
// texture slot, parallax, normal maps, the point lights) rendered by the SceneRenderer with the
// environment term estimated per pixel by Monte Carlo from the environment cube's base level
// (REFERENCE_IBL, shaders/reference/environment_estimator.glsl), accumulated over frames into an
// RGBA32F running mean, and a difference view between it and the real-time (split-sum) frame.
//
// The accumulation restarts whenever anything a frame is made of changes: the SceneDescription
// (display and comparison settings excepted: they only re-run the display pass), the renderer's
// environment / model / OCIO config (SceneRenderer::resourceGeneration) or the size. The real-time
// frame it is compared with is rendered once per restart. Under a frame budget (the editor) a pass
// over the image is split into bands of rows, one per render(), so no frame holds the UI thread for
// long however costly the scene's samples are.
//
// Every environment and light sample is traced against the scene (issue 22): the sphere and the
// plane as exact shapes, the model's triangles under a BVH (render/ray_scene.h, uploaded here, traced
// by shaders/reference/scene_rays.glsl). Occlusion only: light between objects is not followed.
//
// Needs a current GL 4.5 context, like the SceneRenderer it draws with.

#include "gl/gl_objects.h"
#include "gl/shader_library.h"
#include "render/scene_renderer.h"
#include "scene/scene_description.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

namespace lookbench {
namespace render {
struct ModelRays;    // render/ray_scene.h
class ModelRaysJob; // render/model_rays_job.h
}

enum class ReferenceView {
    Reference,  // the accumulated Monte Carlo image through the display pass (comparison panes too)
    Difference, // signed relative luminance error of the real-time frame against it, as a heat map
};

struct ReferenceSettings {
    int samplesPerFrame = 8;        // per pixel per frame; each is one specular and one diffuse direction
    int maxSamplesPerPixel = 1024;  // the accumulation stops here: render() then only redisplays
    // > 0 (the editor): a render() adds samples to as many rows as fit in this time, measured, so a
    // pass over the image takes several frames and the UI thread is never held for long; rows not
    // yet in the first pass show the real-time frame. 0: every render() is one whole pass (headless,
    // tests: the same inputs give the same images).
    double frameBudgetMs = 0.0;
    ReferenceView view = ReferenceView::Reference;
    float differenceRange = 0.25f;  // relative luminance error shown at full heat-map colour (+-)
    bool operator==(const ReferenceSettings&) const = default;
};

struct ReferenceStats {
    int samplesPerPixel = 0;      // accumulated so far (0 before the first frame)
    int frames = 0;               // passes in the mean (one per render() without a frame budget)
    double lastFrameMs = 0.0;     // wall clock of the last render() that added samples (GL finished)
    double totalMs = 0.0;         // since the last restart, the real-time frame included
    double rmsDifference = 0.0;   // RMS of real-time - reference over object pixels and RGB, scene-linear
    double rmsRelativeDifference = 0.0; // RMS of the relative luminance error over object pixels
    double objectPixels = 0.0;    // coverage-weighted count of the pixels the RMS is taken over
    bool converged = false;       // samplesPerPixel reached maxSamplesPerPixel
    bool buildingModelRays = false; // the model's BVH is being built (setBackgroundRays): no samples yet
    double passProgress = 0.0;    // share of the image's rows done in the pass under way (frameBudgetMs)
    int lastRows = 0;             // rows the last render() added samples to
};

class ReferenceRenderer {
public:
    ReferenceRenderer(ShaderLibrary& shaders, SceneRenderer& renderer);
    ~ReferenceRenderer();
    ReferenceRenderer(const ReferenceRenderer&) = delete;
    ReferenceRenderer& operator=(const ReferenceRenderer&) = delete;

    // Samples per frame and the cap apply from the next frame (the mean weights frames by their
    // sample counts, so mixing counts is exact); a lower cap than the samples so far stops at once.
    void setSettings(const ReferenceSettings& settings);
    const ReferenceSettings& settings() const { return m_settings; }

    // Adds one frame of samples (restarting first if the scene changed) unless the cap is reached,
    // then draws the chosen view into target. Throws what the SceneRenderer throws.
    void render(const SceneDescription& scene, const RenderTarget& target);
    // Whether render() with this scene and size would add samples (false once converged): the
    // editor keeps scheduling frames only while this holds.
    bool wantsMoreFrames(const SceneDescription& scene, int width, int height) const;
    // Forgets the accumulation; the next render() starts again.
    void reset();
    // The editor: a new model's BVH is built on a thread of its own (render/model_rays_job.h) while
    // render() draws the real-time frame and wantsMoreFrames() is false; `ready` runs on that thread
    // when the BVH is (it must schedule a frame; thread-safe, quick). Not set (headless, tests): the
    // first frame of a new model builds it, so every frame is the same for the same inputs.
    void setBackgroundRays(std::function<void()> ready);

    const ReferenceStats& stats() const { return m_stats; }
    // The reference mean and the real-time frame it is compared with, scene-linear RGB, rows from
    // the TOP (empty before the first render()).
    std::vector<float> readReferencePixels(int* width, int* height) const;
    std::vector<float> readRealtimePixels(int* width, int* height) const;
    // One texel of the reference mean (x from the left, y from the top): what the pixel probe reads
    // while the reference shows. Black outside the frame or before the first render().
    glm::vec3 readReferenceTexel(int x, int rowFromTop) const;
    // How often this renderer built the model's BVH: once per model shown, not per move (issue 22).
    int bvhBuilds() const { return m_bvhBuilds; }
    int width() const { return m_width; }
    int height() const { return m_height; }

private:
    bool sameFrameContent(const SceneDescription& scene, int width, int height) const;
    void restart(const SceneDescription& scene, int width, int height);
    // One pass's samples for rows [rowFromTop, rowFromTop + rows) (past the bottom allowed: a band
    // keeps its size), the whole image when that is what they are.
    void accumulateRows(const SceneDescription& scene, int rowFromTop, int rows, int samples);
    // Rows for the next render() under frameBudgetMs (the image's height without one).
    int bandRows() const;
    // mean += (frame - mean) * weight over `rows` of the frame's rows from its bottom, landing at mean
    // row `meanRow` (GL rows from the bottom; outside the mean is skipped).
    void blendIntoMean(GLuint frame, float weight, int meanRow, int rows);
    void measureDifference();
    void drawDifference(const RenderTarget& target);
    // The environment's importance-sampling distribution (math/reference_environment_sampling.h).
    void buildEnvironmentSampling();
    // The RayScene of `scene`'s objects and the renderer's model, uploaded (rebuilt only when the
    // objects or the model changed: a material edit keeps the BVH).
    void uploadRayScene(const SceneDescription& scene);
    // With background rays: whether the shown model's BVH is still being built (starting the build).
    bool waitForModelRays(const SceneDescription& scene);
    void bindRayScene() const;

    ShaderLibrary& m_shaders;
    SceneRenderer& m_renderer;
    ReferenceSettings m_settings;
    ReferenceStats m_stats;
    std::optional<SceneDescription> m_scene; // what the mean was made of (display parts neutralised)
    std::uint64_t m_generation = 0;
    int m_width = 0, m_height = 0;
    std::uint32_t m_frameSeed = 0; // never reused after a restart, so a new mean gets new samples
    int m_passRow = 0;       // rows from the top done in the pass under way
    int m_passSamples = 0;   // that pass's samples per pixel
    double m_msPerRow = 0.0; // measured cost of a row of a pass, kept across restarts (frameBudgetMs)
    gl::Texture m_mean;     // RGBA32F running mean; alpha - 1 = object coverage
    gl::Texture m_realtime; // RGBA16F copy of the real-time frame
    gl::Buffer m_environmentCdf;         // SSBO binding 1
    gl::Texture m_environmentDensity;    // R32F cube, on kUnitEnvironmentDensity
    int m_environmentFace = 0;
    gl::Buffer m_uniforms;
    gl::Buffer m_sceneUniforms;   // UBO binding 4 (RaySceneUniforms)
    gl::Buffer m_bvhNodes;        // SSBO binding 2
    gl::Buffer m_bvhTriangles;    // SSBO binding 3
    std::optional<SceneObjects> m_rayObjects; // what the uploaded RayScene was built from
    std::uint64_t m_rayGeneration = 0;
    std::weak_ptr<const ModelData> m_rayModel;          // the model m_modelRays was built from
    std::shared_ptr<const render::ModelRays> m_modelRays; // its BVH in model space, uploaded once
    bool m_bvhStale = false; // m_modelRays is newer than the uploaded buffers
    std::function<void()> m_raysReady;          // setBackgroundRays
    std::unique_ptr<render::ModelRaysJob> m_raysJob;
    int m_bvhBuilds = 0;
    gl::Buffer m_partialSums;
    gl::VertexArray m_emptyVao;
};

} // namespace lookbench
