#include "render/scene_renderer.h"

#include "display/display_pass.h"
#include "gl/texture_readback.h"
#include "geometry/primitives.h"
#include "math/tonemap.h"
#include "render/draw_list.h"
#include "render/draw_submission.h"
#include "render/environment_bindings.h"
#include "render/frame_path.h"
#include "render/frame_uniforms.h"
#include "render/gpu_mesh.h"
#include "render/gpu_timer_ring.h"
#include "render/gpu_uniforms.h"
#include "render/ground_occlusion_texture.h"
#include "render/material_gpu.h"
#include "render/model_gpu.h"
#include "render/program_cache.h"
#include "render/render_targets.h"
#include "render/shadow_casters.h"
#include "render/shadow_catcher.h"
#include "render/shadow_pass.h"
#include "render/sky_pass.h"
#include "render/sun_light.h"
#include "render/sun_shadow_pass.h"
#include "render/texture_cache.h"
#include "render/tiled_render.h"

#include <algorithm>
#include <array>
#include <functional>
#include <optional>
#include <utility>

namespace lookbench {

using namespace render;

namespace {
// Tessellation of the preview sphere: 64 x 64 keeps the silhouette and the highlight smooth at
// viewport sizes while staying cheap enough for the 7 x 7 grid benchmark.
constexpr int kSphereSegments = 64;
constexpr int kSphereRings = 64;

} // namespace

struct SceneRenderer::Impl {
    explicit Impl(ShaderLibrary& s) : shaders(s), programs(s), display(s), sky(programs) {}

    ShaderLibrary& shaders;
    ProgramCache programs;
    DisplayPass display;
    SkyPass sky;
    std::shared_ptr<const EnvironmentMaps> environment;
    std::shared_ptr<const ModelData> model;
    std::unique_ptr<ModelGpu> modelGpu;
    DrawSources sources; // the meshes' bounds and the model's materials, for buildDrawList
    EnvironmentBindings environmentBindings;
    RenderTargets targets;
    TextureCache textures;
    GpuMesh sphere{makeUvSphere(1.0f, kSphereSegments, kSphereRings)};
    GpuMesh plane{makeGroundPlane(1, 1.0f)};
    GpuMesh gizmo{makeUvSphere(1.0f, 16, 8)};
    // The parallax march samples the height map up to 2 x 128 times per pixel: trilinear only, as
    // anisotropic filtering there multiplies the cost (llvmpipe filters it in software) for no gain
    // in a depth value.
    gl::Sampler heightSampler = gl::createSampler();
    gl::Buffer frameUbo = gl::createBuffer();
    DrawList drawList; // this frame's, refilled in place
    DrawSubmission draws;
    std::unique_ptr<ShadowPass> shadows; // issue 22: made by the first frame with USE_POINT_SHADOWS
    gl::Buffer contactOcclusion;         // issue 22: the occluding sphere (UBO binding 6), made on first use
    std::unique_ptr<GroundOcclusionTexture> groundOcclusion; // issue 22: the model's, made on first use
    std::unique_ptr<SunShadowPass> sun;  // issue 22: made by the first frame with USE_SUN_LIGHT
    GpuTimerRing timers;
    MaterialTextures editedTextures;
    std::array<TextureRef, kTextureSlotCount> editedTextureRefs;
    bool editedTexturesValid = false;
    std::string lastKey;
    std::uint32_t lastKeyBits = 0;
    bool lastKeySampled = false;
    int drawCalls = 0;
    int culledDraws = 0;     // draws of this frame outside the view frustum (not issued)
    int extraLightCount = 0; // enabled SceneDescription::extraLights, as the frame uniforms count them
    bool sampledSpecular = false; // RenderOptions::sampledSpecular of the frame being drawn
    std::string lastDisplayError;
    std::vector<std::string> displayErrors;
    bool referenceIbl = false; // renderHdrOnly(..., true): REFERENCE_IBL programs
    bool hdrOnly = false;      // renderHdrOnly: no display pass
    // The frame being drawn writes display-encoded colour with this tonemapper (direct display);
    // empty: scene-linear HDR for the display pass.
    std::optional<Tonemapper> directTonemapper;
    bool directDisplayAllowed = true; // setDirectDisplay
    bool modelHasBlending = false;    // the model has a material with alpha mode BLEND
    bool coverageBounds = true;       // setCoverageBounds
    ViewWindow viewWindow;            // setViewWindow
    // What the frame's draws can cover (buildDrawList): a multisampled frame with the sky in the
    // resolve clears and resolves its samples only inside it.
    PixelRect coverage;
    // After a direct frame the HDR target does not hold it: the scene is kept so that an HDR read
    // (readHdrPixels, hdrTexture) can render it then.
    bool hdrStale = false;
    SceneDescription directScene;
    ViewWindow directWindow; // the view window directScene was drawn with
    // The resolve wrote the displayed picture from the multisampled target: the resolved HDR
    // texture is made on the first HDR read instead, with this frame's background.
    bool resolvePending = false;
    BackgroundMode pendingBackground = BackgroundMode::Environment;

    bool environmentValid() const { return environment && environment->valid(); }
    PixelRect viewportRect() const { return {0, 0, targets.width(), targets.height()}; }
    bool skyResolves() const { return skyInResolve(targets.samples(), referenceIbl); }

    GLuint pbrProgram(const ShaderKey& key)
    {
        ProgramVariant v;
        v.features = key;
        v.extraPointLights = extraLightCount;
        v.referenceIbl = referenceIbl;
        v.sampledSpecular = sampledSpecular;
        v.directDisplay = directTonemapper;
        return programs.get(v);
    }
    GLuint gizmoProgram()
    {
        ProgramVariant v;
        v.pass = ProgramPass::Gizmo;
        v.directDisplay = directTonemapper;
        return programs.get(v);
    }
    SkyFrame skyFrame(BackgroundMode background)
    {
        return {environment.get(), background, directTonemapper, {coverage, viewportRect(), &drawCalls}};
    }

    void bindEnvironment() const { environmentBindings.bind(environment.get()); }

    // The frame's draws as programs and uniform slots (render/draw_list.h decides what they are).
    void prepareDraws(const SceneDescription& scene, const FrameUniforms& frame);
    // The multisample resolve with the sky composited behind the samples, into `framebuffer`: the
    // resolve texture (scene-linear) or, while directTonemapper is set, the caller's target.
    void resolveWithSky(GLuint framebuffer, BackgroundMode background);
    // Everything of a frame but the timer query and the stats: forward pass, sky, then the display
    // into `target` by the path render/frame_path.h chooses (HDR only when showDisplay is false).
    FramePath drawFrame(const SceneDescription& scene, const RenderTarget& target, bool showDisplay);
    // Makes the last frame's HDR image if the frame did not (direct display, displayed resolve).
    void ensureHdr();

    // Issue 22 (bake thread): the ground occlusion map's worker, and how frames wait for it.
    bool backgroundWork = false;
    std::function<void()> backgroundListener;
    void ensureGroundOcclusion()
    {
        if (groundOcclusion)
            return;
        groundOcclusion = std::make_unique<GroundOcclusionTexture>();
        groundOcclusion->setBackground(backgroundWork);
        groundOcclusion->setListener(backgroundListener);
    }
};

void SceneRenderer::Impl::prepareDraws(const SceneDescription& scene, const FrameUniforms& frame)
{
    const ShaderKey sceneKey =
        withSunFeatures(sceneFeatures(scene, environmentValid()), environment.get(), scene.environment, referenceIbl);
    extraLightCount = enabledExtraLights(scene);
    sampledSpecular = scene.options.sampledSpecular;
    // The edited material: shared by the sphere, the plane and (when applied) the model.
    // Texture look-ups build cache keys (strings): only redo them when the material's maps changed.
    if (!editedTexturesValid || editedTextureRefs != scene.material.textures) {
        editedTextures = resolveMaterialTextures(scene.material, textures);
        editedTextureRefs = scene.material.textures;
        editedTexturesValid = true;
    }
    DrawList& list = drawList;
    buildDrawList(scene, frame, targets.width(), targets.height(), sceneKey,
                  materialKey(ShaderKey{}, scene.material, editedTextures), sources, coverageBounds, list);
    draws.build(list, {&sphere, &plane, &gizmo, modelGpu.get()}, {materialUniforms(scene.material, editedTextures), &editedTextures},
                [this](const ShaderKey& k) { return pbrProgram(k); });
    culledDraws = int(list.culled.size());
    coverage = list.coverage;
    // The frame-wide variant bit the material key lacks is named with it (program_variant.h).
    const bool sampled = sampledSpecular && !referenceIbl && list.shownKey.has(ShaderFeature::UseIbl) &&
                         !list.shownKey.has(ShaderFeature::MaterialIridescence);
    if (list.shownKey.bits() != lastKeyBits || sampled != lastKeySampled || lastKey.empty()) {
        lastKey = list.shownKey.toString() + (sampled ? "|SAMPLED_SPECULAR_IBL" : "");
        lastKeyBits = list.shownKey.bits();
        lastKeySampled = sampled;
    }
}

void SceneRenderer::Impl::resolveWithSky(GLuint framebuffer, BackgroundMode background)
{
    // An HDR read may come after other renderers used the shared bindings.
    glBindBufferBase(GL_UNIFORM_BUFFER, kFrameUniformBinding, frameUbo.id());
    bindEnvironment();
    sky.resolve(skyFrame(background), framebuffer, targets.width(), targets.height(), targets.multisampleTexture(),
                targets.samples());
}

FramePath SceneRenderer::Impl::drawFrame(const SceneDescription& scene, const RenderTarget& target, bool showDisplay)
{
    drawCalls = 0;
    hdrStale = false;
    resolvePending = false;
    targets.ensure(target.width, target.height, scene.options.msaaSamples);
    FramePathInputs in;
    in.shortcutsAllowed = directDisplayAllowed;
    in.showDisplay = showDisplay;
    in.targetHasSize = target.width > 0 && target.height > 0;
    in.targetIsFrameSized = target.width == targets.width() && target.height == targets.height();
    in.onePane = scene.compare.mode == CompareView::Mode::Off;
    in.displayFastPath = DisplayPass::isFastPath(scene.display);
    in.referenceIbl = referenceIbl;
    in.samples = targets.samples();
    // The catcher blends over the sky, and the edited material may blend too.
    in.blending = modelHasBlending || drawsShadowCatcher(scene) || scene.material.alphaMode == AlphaMode::Blend;
    const std::optional<DisplayAttachment> colour =
        wantsDirectDisplay(in) ? plainDisplayAttachment(target.framebuffer, target.width, target.height) : std::nullopt;
    const FramePath path = chooseFramePath(in, colour.has_value());
    const bool direct = path == FramePath::DirectDisplay;
    const GLuint framebuffer = direct ? targets.directFramebuffer(*colour) : targets.drawFramebuffer();
    directTonemapper = direct ? std::optional(scene.display.tonemapper) : std::nullopt;

    FrameUniforms frame = makeFrameUniforms(scene, environmentValid() ? environment->prefilterLevels : 1,
                                            targets.width(), targets.height(), viewWindow);
    frame.display = glm::vec4(tonemap::exposureScale(scene.display.exposureEV), scene.display.whitePoint, 0.0f, 0.0f);
    // A direct frame's skybox gets the exposure in its scales (exposedSceneOutput()): per sky pixel,
    // on llvmpipe, every uniform read and product costs (measured: docs/performance.md).
    const float skyExposure = direct ? frame.display.x : 1.0f;
    frame.sky = glm::vec4(frame.environment.x * skyExposure, skyExposure, 0.0f, 0.0f);
    glNamedBufferSubData(frameUbo.id(), 0, sizeof(FrameUniforms), &frame);
    glBindBufferBase(GL_UNIFORM_BUFFER, kFrameUniformBinding, frameUbo.id());
    prepareDraws(scene, frame);
    if (!referenceIbl && sceneFeatures(scene, environmentValid()).has(ShaderFeature::UseContactOcclusion)) {
        if (!contactOcclusion) {
            contactOcclusion = gl::createBuffer();
            glNamedBufferData(contactOcclusion.id(), sizeof(glm::vec4), nullptr, GL_DYNAMIC_DRAW);
        }
        const glm::vec4 sphere = contactOccluderSphere(scene.objects.sphereTransform);
        glNamedBufferSubData(contactOcclusion.id(), 0, sizeof(sphere), &sphere);
        glBindBufferBase(GL_UNIFORM_BUFFER, kContactOcclusionBinding, contactOcclusion.id());
    }
    if (!referenceIbl && drawsModelOcclusion(drawList)) {
        ensureGroundOcclusion();
        groundOcclusion->update(model, {model.get(), scene.objects.modelTransform, scene.objects.planeTransform, {}});
        groundOcclusion->bind();
    }
    // The reference traces its shadows (reference/scene_rays.glsl): only real-time frames need the map.
    const bool shadowMap = !referenceIbl && sceneFeatures(scene, environmentValid()).has(ShaderFeature::UsePointShadows);
    if (shadowMap) {
        if (!shadows)
            shadows = std::make_unique<ShadowPass>(shaders);
        const CasterBounds casters = shadowCasterBounds(drawList, sources);
        const ShadowFrustum frustum = casters.any ? pointShadowFrustum(scene.light.position, casters.centre, casters.radius)
                                                  : ShadowFrustum{};
        drawCalls += shadows->render(frustum, scene.light.size,
                                     [this](const ShadowDepthProgramFor& p) { return draws.drawShadowCasters(p); });
        shadows->bind();
    }
    // The sun split off the environment (issue 22): its uniforms, and its shadow map when asked.
    const ShaderKey sunKey = withSunFeatures(ShaderKey{}, environment.get(), scene.environment, referenceIbl);
    const bool sunLight = sunKey.has(ShaderFeature::UseSunLight);
    const bool sunShadows = sunKey.has(ShaderFeature::UseSunShadows);
    if (sunLight) {
        if (!sun)
            sun = std::make_unique<SunShadowPass>(shaders);
        const CasterBounds casters = shadowCasterBounds(drawList, sources);
        const SunShadowFrustum frustum =
            casters.any ? sunShadowFrustum(sunWorldDirection(environment->sun, scene.environment), casters.centre,
                                           casters.radius)
                        : SunShadowFrustum{};
        drawCalls += sun->prepare(environment->sun, scene, sunShadows, frustum,
                                  [this](const ShadowDepthProgramFor& p) { return draws.drawShadowCasters(p); });
        sun->bind(sunShadows);
    }

    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    glViewport(0, 0, targets.width(), targets.height());
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_BLEND);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_TRUE);
    // With the sky composited by the resolve, alpha 0 marks samples no surface covers.
    const bool skyLater = skyResolves();
    const float clearColor[4] = {0.0f, 0.0f, 0.0f, skyLater ? 0.0f : 1.0f};
    const float clearDepth = 1.0f;
    if (skyLater && coverage != viewportRect()) {
        // The resolve shows the sky alone outside the coverage rectangle and never reads the
        // samples there: only those inside need clearing.
        targets.clearSamples(coverage, glm::vec4(0.0f), clearDepth);
    } else {
        glClearNamedFramebufferfv(framebuffer, GL_COLOR, 0, clearColor);
        glClearNamedFramebufferfv(framebuffer, GL_DEPTH, 0, &clearDepth);
    }
    if (targets.samples() > 1)
        glEnable(GL_MULTISAMPLE);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    // Filtering across cube faces: without it rough reflections show the cube's edges.
    glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
    bindEnvironment();
    glBindSampler(kUnitHeight, heightSampler.id());

    drawCalls += draws.drawOpaque();
    // Light gizmo: opaque, so it goes before the sky and the transparent pass.
    drawCalls += draws.drawGizmo(gizmoProgram());
    // Sky at infinity, where nothing else is, without depth writes; multisampled frames composite it
    // in the resolve instead.
    glDepthMask(GL_FALSE);
    if (!skyLater)
        sky.drawSkybox(skyFrame(scene.environment.background));
    if (draws.hasBlended()) {
        glEnable(GL_BLEND);
        glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA); // the shader writes premultiplied colour
        drawCalls += draws.drawBlended();
        glDisable(GL_BLEND);
    }
    glDepthMask(GL_TRUE);
    if (path == FramePath::DisplayPass || path == FramePath::HdrOnly) {
        if (skyLater)
            resolveWithSky(targets.resolvedFramebuffer(), scene.environment.background);
        else
            targets.resolve();
    }
    glBindSampler(kUnitHeight, 0); // unit 3 may be an OCIO LUT unit of the display pass
    if (shadowMap) {
        glBindSampler(kUnitShadowCompare, 0);
        glBindSampler(kUnitShadowDepth, 0);
    }
    if (groundOcclusion)
        glBindSampler(kUnitGroundOcclusion, 0);
    if (sunLight)
        SunShadowPass::unbind(sunShadows);
    // The display pass draws a full-screen triangle into a framebuffer that may have a depth buffer
    // of its own (QOpenGLWidget's): leave no depth test or culling behind for it or the caller.
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glBindVertexArray(0);
    glUseProgram(0);

    hdrStale = direct;
    if (direct) {
        // The picture is in the caller's colour buffer already. The HDR target is rendered only if
        // someone reads it.
        targets.detachDirect();
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, target.framebuffer);
        directScene = scene;
        directWindow = viewWindow;
    } else if (path == FramePath::DisplayResolve) {
        // The resolve ends with the display pass's fast path (sceneOutput()) into the caller's target.
        directTonemapper = scene.display.tonemapper;
        resolveWithSky(target.framebuffer, scene.environment.background);
        resolvePending = true;
        pendingBackground = scene.environment.background;
    } else if (path == FramePath::DisplayPass) {
        // Exposure, tonemapper and encoding into the caller's framebuffer (a size mismatch is the
        // display pass's to handle). A comparison (scene.compare) re-runs only the display pass per
        // pane on the same HDR texture; with it off, comparePanes() is the one whole-target pane.
        display.drawPanes(targets.resolvedTexture(), target.framebuffer, target.width, target.height,
                          comparePanes(scene));
    }
    directTonemapper.reset();
    return path;
}

SceneRenderer::SceneRenderer(ShaderLibrary& shaders) : m_impl(std::make_unique<Impl>(shaders))
{
    glNamedBufferData(m_impl->frameUbo.id(), sizeof(FrameUniforms), nullptr, GL_DYNAMIC_DRAW);
    const GLuint hs = m_impl->heightSampler.id();
    glSamplerParameteri(hs, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glSamplerParameteri(hs, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glSamplerParameteri(hs, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glSamplerParameteri(hs, GL_TEXTURE_WRAP_T, GL_REPEAT);
    m_impl->sources.sphere = m_impl->sphere.bounds();
    m_impl->sources.plane = m_impl->plane.bounds();
    m_impl->sources.gizmo = m_impl->gizmo.bounds();
}

SceneRenderer::~SceneRenderer() = default;

void SceneRenderer::setEnvironment(std::shared_ptr<const EnvironmentMaps> environment)
{
    m_impl->environment = std::move(environment);
    m_impl->sky.invalidate();
    ++m_resourceGeneration;
}

std::shared_ptr<const EnvironmentMaps> SceneRenderer::environment() const
{
    return m_impl->environment;
}

std::shared_ptr<const ModelData> SceneRenderer::model() const
{
    return m_impl->model;
}

void SceneRenderer::setDirectDisplay(bool allowed)
{
    m_impl->directDisplayAllowed = allowed;
}

void SceneRenderer::setCoverageBounds(bool allowed)
{
    m_impl->coverageBounds = allowed;
}

void SceneRenderer::setViewWindow(const ViewWindow& window)
{
    m_impl->viewWindow = window;
}

const ViewWindow& SceneRenderer::viewWindow() const
{
    return m_impl->viewWindow;
}

void SceneRenderer::setModel(std::shared_ptr<const ModelData> model)
{
    Impl& d = *m_impl;
    d.model = std::move(model);
    d.modelGpu = d.model ? std::make_unique<ModelGpu>(*d.model) : nullptr;
    d.modelHasBlending = false;
    d.sources.model = d.modelGpu ? d.model.get() : nullptr;
    d.sources.primitives.clear();
    d.sources.modelMaterials.clear();
    const auto drawMaterial = [](const ModelGpu::Material& m) {
        return DrawMaterial{materialKey(ShaderKey{}, m.material, m.textures), m.alphaMode, m.doubleSided};
    };
    if (d.modelGpu) {
        for (size_t i = 0; i < d.model->primitives.size(); ++i)
            d.sources.primitives.push_back(d.modelGpu->mesh(int(i)).bounds());
        for (size_t i = 0; i < d.model->materials.size(); ++i)
            d.sources.modelMaterials.push_back(drawMaterial(d.modelGpu->material(int(i))));
        d.sources.defaultMaterial = drawMaterial(d.modelGpu->material(-1));
        for (const ModelPrimitive& p : d.model->primitives)
            if (d.modelGpu->material(p.material).alphaMode == AlphaMode::Blend)
                d.modelHasBlending = true;
    }
    d.draws.setModelMaterialCount(d.model ? d.model->materials.size() : 0);
    if (d.groundOcclusion)
        d.groundOcclusion->invalidate(); // a new model may sit at the old one's address
    ++m_resourceGeneration;
}

void SceneRenderer::renderHdrOnly(const SceneDescription& scene, int width, int height, bool referenceIbl)
{
    m_impl->hdrOnly = true;
    m_impl->referenceIbl = referenceIbl;
    try {
        render(scene, RenderTarget{0, width, height});
    } catch (...) {
        m_impl->hdrOnly = m_impl->referenceIbl = false;
        throw;
    }
    m_impl->hdrOnly = m_impl->referenceIbl = false;
}

void SceneRenderer::Impl::ensureHdr()
{
    if (!resolvePending && !hdrStale)
        return;
    // This runs inside an HDR read: leave the caller's framebuffers, viewport and scissor test as
    // they were (a resolve blit obeys the scissor test, so it is off meanwhile).
    GLint boundDraw = 0, boundRead = 0, viewport[4] = {};
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &boundDraw);
    glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &boundRead);
    glGetIntegerv(GL_VIEWPORT, viewport);
    const GLboolean scissor = glIsEnabled(GL_SCISSOR_TEST);
    glDisable(GL_SCISSOR_TEST);
    if (resolvePending) {
        resolveWithSky(targets.resolvedFramebuffer(), pendingBackground);
        resolvePending = false;
    } else {
        const ViewWindow current = std::exchange(viewWindow, directWindow);
        drawFrame(directScene, RenderTarget{0, targets.width(), targets.height()}, false);
        viewWindow = current;
    }
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, GLuint(boundDraw));
    glBindFramebuffer(GL_READ_FRAMEBUFFER, GLuint(boundRead));
    glViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
    if (scissor)
        glEnable(GL_SCISSOR_TEST);
}

void SceneRenderer::render(const SceneDescription& scene, const RenderTarget& target)
{
    Impl& d = *m_impl;
    const size_t programsBefore = d.shaders.compiledProgramCount();
    d.timers.begin();
    const FramePath path = d.drawFrame(scene, target, !d.hdrOnly);
    if (!d.display.lastError().empty() && d.display.lastError() != d.lastDisplayError) {
        d.lastDisplayError = d.display.lastError();
        d.displayErrors.push_back("display: " + d.lastDisplayError);
    }
    if (const auto ms = d.timers.end(d.shaders.compiledProgramCount() != programsBefore))
        m_stats.gpuMs = *ms;
    m_stats.drawCalls = d.drawCalls;
    m_stats.culledDraws = d.culledDraws;
    m_stats.directDisplay = path == FramePath::DirectDisplay;
    m_stats.displayResolved = d.resolvePending;
    const double framePixels = double(d.targets.width()) * double(d.targets.height());
    m_stats.coveredFraction = framePixels > 0.0 ? double(d.coverage.area()) / framePixels : 1.0;
    m_stats.programsCompiledThisFrame = int(d.shaders.compiledProgramCount() - programsBefore);
    m_stats.shaderKey = d.lastKey;
}

std::vector<float> SceneRenderer::readHdrPixels(int* width, int* height)
{
    m_impl->ensureHdr();
    const int w = m_impl->targets.width(), h = m_impl->targets.height();
    if (width)
        *width = w;
    if (height)
        *height = h;
    return gl::readRgbRowsFromTop(m_impl->targets.resolvedTexture(), w, h);
}

void SceneRenderer::setOcioConfig(std::shared_ptr<const OcioConfig> config)
{
    m_impl->editedTexturesValid = false; // the cache may drop its textures
    ++m_resourceGeneration;
    m_impl->display.setOcioConfig(config);
    m_impl->textures.setOcioConfig(std::move(config));
}

DisplayPass& SceneRenderer::displayPass()
{
    return m_impl->display;
}

GLuint SceneRenderer::hdrTexture()
{
    m_impl->ensureHdr();
    return m_impl->targets.resolvedTexture();
}

std::vector<std::string> SceneRenderer::takeTextureNotes()
{
    return m_impl->textures.takeNotes();
}

std::vector<std::string> SceneRenderer::takeTextureErrors()
{
    auto errors = m_impl->textures.takeErrors();
    for (auto& e : std::exchange(m_impl->displayErrors, {}))
        errors.push_back(std::move(e));
    if (m_impl->modelGpu)
        for (auto& e : m_impl->modelGpu->takeErrors())
            errors.push_back(std::move(e));
    return errors;
}

} // namespace lookbench

namespace lookbench {

void SceneRenderer::setBackgroundWork(bool background)
{
    m_impl->backgroundWork = background;
    if (m_impl->groundOcclusion)
        m_impl->groundOcclusion->setBackground(background);
}

void SceneRenderer::setBackgroundListener(std::function<void()> listener)
{
    m_impl->backgroundListener = listener;
    if (m_impl->groundOcclusion)
        m_impl->groundOcclusion->setListener(std::move(listener));
}

BackgroundWorkStatus SceneRenderer::backgroundWorkStatus() const
{
    BackgroundWorkStatus out;
    if (const auto& g = m_impl->groundOcclusion) {
        const render::GroundOcclusionJob::Status s = g->status();
        out.running = s.running;
        out.ready = s.ready;
        out.fraction = s.fraction;
        out.groundOcclusionBakes = s.baked;
        out.groundOcclusionCancelled = s.cancelled;
        out.lastGroundOcclusionMs = s.lastBakeMs;
        out.groundOcclusionUploads = g->bakes();
    }
    return out;
}

} // namespace lookbench
