#pragma once
// Draws one SceneDescription into a framebuffer: HDR forward pass (MSAA, resolved) with PBR shading
// of the sphere / plane / glTF model, skybox and light gizmo, then the display pass (exposure,
// tonemapper, encoding) into the target. Used by the editor's viewport (inside paintGL), by
// `lookbench render` and by the tests, always with a current GL 4.5 context.
//
// Direct display: where the display pass would only apply exposure, a built-in tonemapper and sRGB
// (one pane, image view) to a 1-sample frame without blending, going to an 8-bit framebuffer object
// of the frame's size, the forward pass does that itself (DIRECT_DISPLAY programs) and the frame is
// copied to the target: no HDR target is written and no full-screen pass runs (measured:
// docs/performance.md). The picture is the same to one 8-bit step, where the HDR path's
// half-float rounding moves a value across a step. An HDR read afterwards renders the HDR frame then.
//
// Multisampled frames do not rasterise the sky into every sample: the forward pass clears to
// transparent black, and the resolve (shaders/scene/sky_resolve.frag.glsl) averages the samples and
// composites the sky behind their coverage, one lookup per pixel (the reference mode's frames keep
// the skybox: their alpha marks coverage). With the direct display's settings that resolve writes
// the displayed picture into the target itself; the resolved HDR texture is made by the first HDR
// read.
//
// Coverage bounds: the frame's draws can only touch the union of their projected bounds
// (scene/screen_bounds.h). A multisampled frame clears and resolves the samples inside that
// rectangle only and writes the sky alone around it; a 1-sample frame draws the sky there without
// the depth test. Same picture, bit for bit; around the preview sphere at 1920x1080 about half the
// frame's samples are never touched.
//
// Contract between the renderer and the editor: the editor only calls what is declared here.

#include "gl/shader_library.h"
#include "ibl/environment_maps.h"
#include "scene/scene_description.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace lookbench {

struct ModelData; // renderer/gltf/model_data.h
class DisplayPass; // renderer/display/display_pass.h
class OcioConfig;  // renderer/display/ocio_config.h
struct ViewWindow; // renderer/render/tiled_render.h

// Where a frame goes: a framebuffer (the QOpenGLWidget's defaultFramebufferObject(), or an FBO of
// the headless tools) and its size in device pixels.
struct RenderTarget {
    GLuint framebuffer = 0;
    int width = 0;
    int height = 0;
};

struct FrameStats {
    double gpuMs = 0.0;            // GL_TIME_ELAPSED of the whole frame (previous frame's, never stalls)
    int drawCalls = 0;
    int culledDraws = 0;           // material draws skipped as outside the view frustum
    int programsCompiledThisFrame = 0;
    std::string shaderKey;         // permutation of the main material program, for the UI and tests
                                   // (with |SAMPLED_SPECULAR_IBL when RenderOptions::sampledSpecular draws)
    bool directDisplay = false;    // the frame took the direct display path (see the file comment)
    bool displayResolved = false;  // the MSAA resolve wrote the displayed picture (no display pass)
    double coveredFraction = 1.0;  // share of the frame's pixels inside its coverage rectangle
};

// Long CPU work frames need, run on a worker thread (issue 22: the model's ground occlusion bake).
struct BackgroundWorkStatus {
    bool running = false;  // a bake runs or waits for the worker
    bool ready = false;    // a baked map waits for the next frame to upload it
    float fraction = 0.0f; // of the running bake
    int groundOcclusionBakes = 0;     // finished on the worker
    int groundOcclusionCancelled = 0; // superseded by a newer pose or model before they finished
    int groundOcclusionUploads = 0;   // maps frames put on the GPU (the empty stand-in of a new model included)
    double lastGroundOcclusionMs = 0.0; // the last finished bake, on the worker
};

class SceneRenderer {
public:
    explicit SceneRenderer(ShaderLibrary& shaders);
    ~SceneRenderer();
    SceneRenderer(const SceneRenderer&) = delete;
    SceneRenderer& operator=(const SceneRenderer&) = delete;

    // The baked environment to light with (shared so the editor can keep the old one until a new
    // bake is ready). nullptr: black environment.
    void setEnvironment(std::shared_ptr<const EnvironmentMaps> environment);
    std::shared_ptr<const EnvironmentMaps> environment() const;
    // A loaded glTF model (issue 6); nullptr removes it.
    void setModel(std::shared_ptr<const ModelData> model);
    // The model set last (nullptr: none); the reference traces its triangles (issue 22).
    std::shared_ptr<const ModelData> model() const;

    // Renders `scene` into `target`. Textures named by the material are loaded (and cached by path
    // and colour space) on first use; a texture that fails to load is reported by textureErrors()
    // and treated as absent.
    void render(const SceneDescription& scene, const RenderTarget& target);
    // Reference mode (issue 7, render/reference_renderer.h): renders only the scene-linear HDR frame
    // (hdrTexture(), no display pass) at width x height; with referenceIbl the environment term is the
    // per-pixel Monte Carlo estimate (REFERENCE_IBL programs, reading ReferenceUniforms at UBO binding
    // 3, which the caller binds) instead of the split-sum, and objects write alpha 2 (coverage mark).
    void renderHdrOnly(const SceneDescription& scene, int width, int height, bool referenceIbl);
    // Changes whenever setEnvironment / setModel / setOcioConfig replaced what frames are made of.
    std::uint64_t resourceGeneration() const { return m_resourceGeneration; }

    // The last frame's scene-linear HDR image (after MSAA resolve, before exposure), RGB float,
    // rows from the TOP; for EXR export and the tests. After a frame that went straight to its
    // target (direct display, or a resolve that wrote the displayed picture) this makes the HDR
    // image first: the scene rendered again, or the samples resolved, with the environment (and
    // model) set now.
    // Not const: it may draw.
    std::vector<float> readHdrPixels(int* width, int* height);
    // Whether frames may take the direct display path and the MSAA resolve may write the displayed
    // picture (default true). Off, every frame is resolved into the HDR texture and shown from it by
    // the display pass: for the tests and the benchmark that compare the two.
    void setDirectDisplay(bool allowed);
    // Whether frames use the coverage bounds (see the file comment; default true). Off, every sample
    // is cleared and resolved: for the tests and benchmarks that compare the two.
    void setCoverageBounds(bool allowed);

    // The part of the view the next frames show (a tile of a larger image: render/tiled_export.h);
    // the whole view by default. Frames keep it until it is set again.
    void setViewWindow(const ViewWindow& window);
    const ViewWindow& viewWindow() const;

    const FrameStats& lastFrame() const { return m_stats; }
    // Texture load failures (naming the file), glTF parts that could not be represented, and display
    // pass errors (e.g. a missing OCIO view), each reported once.
    std::vector<std::string> takeTextureErrors();
    // What texture loading changed without refusing (reduced to the GPU's size limit, NaN or Inf set
    // to 0), naming the file, each reported once.
    std::vector<std::string> takeTextureNotes();

    // The OCIO config used by the display pass (display/view) and by textures in an OCIO colour
    // space. Changing it reloads those textures on next use.
    void setOcioConfig(std::shared_ptr<const OcioConfig> config);
    // The display pass the frame ends with, for panes (wipe / quad comparisons) of the same HDR image.
    DisplayPass& displayPass();
    // The resolved scene-linear HDR texture of the last frame (GL_TEXTURE_2D, RGBA16F, bottom-left
    // origin); rendered now after a direct-display frame, as readHdrPixels does.
    GLuint hdrTexture();

    // Issue 22 (bake thread): the ground occlusion map is baked on a worker thread. Off (the default:
    // headless renders, exports, tests) a frame waits for its own pose's map, so its picture is
    // deterministic; on (the editor) a frame never waits and draws the previous map carried along
    // (render/ground_occlusion_texture.h) until the next frame after the bake uploads the new one.
    void setBackgroundWork(bool background);
    // Runs on the worker thread as a bake progresses and when it ends: schedule a frame (thread-safe,
    // quick). It is not called after the renderer is destroyed (its destructor joins the worker);
    // replacing it does not wait for a call of the old one already under way: only destruction does.
    void setBackgroundListener(std::function<void()> listener);
    BackgroundWorkStatus backgroundWorkStatus() const;

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
    FrameStats m_stats;
    std::uint64_t m_resourceGeneration = 0;
};

} // namespace lookbench
