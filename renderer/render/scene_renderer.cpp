#include "render/scene_renderer.h"

#include "display/display_pass.h"
#include "gl/full_screen_pass.h"
#include "geometry/primitives.h"
#include "ibl/brdf_lut.h"
#include "math/tonemap.h"
#include "render/gpu_uniforms.h"
#include "render/material_gpu.h"
#include "render/model_gpu.h"
#include "render/render_targets.h"
#include "render/sky_faces.h"
#include "render/texture_cache.h"
#include "scene/camera.h"
#include "scene/frustum.h"
#include "render/gpu_mesh.h"
#include "scene/screen_bounds.h"
#include "render/shader_key.h"
#include "scene/transform.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <optional>
#include <unordered_map>
#include <utility>

namespace lookbench {

using namespace render;

namespace {
// Tessellation of the preview sphere: 64 x 64 keeps the silhouette and the highlight smooth at
// viewport sizes while staying cheap enough for the 7 x 7 grid benchmark.
constexpr int kSphereSegments = 64;
constexpr int kSphereRings = 64;
constexpr float kGizmoRadius = 0.06f;
// HDR value of the gizmo's brightest channel: visible against a bright sky after tonemapping.
constexpr float kGizmoBrightness = 4.0f;
constexpr int kTimerQueries = 3;

gl::Texture makeConstantCube(const glm::vec4& value)
{
    gl::Texture t = gl::createTexture(GL_TEXTURE_CUBE_MAP);
    glTextureStorage2D(t.id(), 1, GL_RGBA16F, 1, 1);
    glClearTexImage(t.id(), 0, GL_RGBA, GL_FLOAT, &value[0]);
    return t;
}

GLint uniformAlignment()
{
    GLint a = 256;
    glGetIntegerv(GL_UNIFORM_BUFFER_OFFSET_ALIGNMENT, &a);
    return std::max(a, 16);
}
} // namespace

// A growable UBO of equally sized, aligned slots; one glNamedBufferSubData per frame uploads all of
// them and each draw binds its slot with glBindBufferRange. Grows by doubling, so a steady scene never
// allocates.
class SlotBuffer {
public:
    void init(std::size_t slotSize, std::size_t alignment)
    {
        m_stride = (slotSize + alignment - 1) / alignment * alignment;
        m_slotSize = slotSize;
    }
    void begin() { m_count = 0; }
    int add(const void* data)
    {
        if ((m_count + 1) * m_stride > m_staging.size())
            m_staging.resize(std::max<std::size_t>(m_staging.size() * 2, m_stride * 16));
        std::memcpy(m_staging.data() + m_count * m_stride, data, m_slotSize);
        return int(m_count++);
    }
    void upload()
    {
        if (m_staging.size() > m_capacityBytes) {
            m_buffer = gl::createBuffer();
            m_capacityBytes = m_staging.size();
            glNamedBufferData(m_buffer.id(), GLsizeiptr(m_capacityBytes), nullptr, GL_DYNAMIC_DRAW);
        }
        if (m_count)
            glNamedBufferSubData(m_buffer.id(), 0, GLsizeiptr(m_count * m_stride), m_staging.data());
    }
    void bind(GLuint binding, int slot) const
    {
        glBindBufferRange(GL_UNIFORM_BUFFER, binding, m_buffer.id(), GLintptr(std::size_t(slot) * m_stride),
                          GLsizeiptr(m_slotSize));
    }

private:
    gl::Buffer m_buffer;
    std::vector<unsigned char> m_staging;
    std::size_t m_capacityBytes = 0, m_stride = 0, m_slotSize = 0, m_count = 0;
};

struct DrawItem {
    const GpuMesh* mesh = nullptr;
    GLuint program = 0;
    int objectSlot = 0;
    int materialSlot = 0;
    const MaterialTextures* textures = nullptr;
    bool cullBackFaces = true;
    bool frontFaceClockwise = false;
    bool blend = false;
};

struct SceneRenderer::Impl {
    explicit Impl(ShaderLibrary& s) : shaders(s), display(s) {}

    ShaderLibrary& shaders;
    DisplayPass display;
    std::shared_ptr<const EnvironmentMaps> environment;
    std::shared_ptr<const ModelData> model;
    std::unique_ptr<ModelGpu> modelGpu;
    BrdfLut brdfLut;
    RenderTargets targets;
    TextureCache textures;
    GpuMesh sphere{makeUvSphere(1.0f, kSphereSegments, kSphereRings)};
    GpuMesh plane{makeGroundPlane(1, 1.0f)};
    GpuMesh skybox{makeSkyboxCube()};
    SkyFaces skyFaces; // the environment's sky for the 1-sample skybox
    GpuMesh gizmo{makeUvSphere(1.0f, 16, 8)};
    gl::Texture blackCube = makeConstantCube(glm::vec4(0.0f));
    gl::VertexArray emptyVao = gl::createVertexArray(); // the resolve's full-screen triangle has no vertex data
    // The parallax march samples the height map up to 2 x 128 times per pixel: trilinear only, as
    // anisotropic filtering there multiplies the cost (llvmpipe filters it in software) for no gain
    // in a depth value.
    gl::Sampler heightSampler = gl::createSampler();
    gl::Sampler skySampler = gl::createSampler();
    gl::Buffer frameUbo = gl::createBuffer();
    SlotBuffer objects, materials;
    // Keys: ShaderKey bits (pbr) or background mode and resolve samples (sky), and outputVariant()
    // above bit 32.
    std::unordered_map<std::uint64_t, GLuint> pbrPrograms;
    std::unordered_map<std::uint64_t, GLuint> backgroundPrograms;
    std::unordered_map<int, GLuint> gizmoPrograms;
    std::array<gl::Query, kTimerQueries> timers;
    std::array<bool, kTimerQueries> timerPending{};
    std::array<bool, kTimerQueries> timerCompiled{};
    long long frameIndex = 0;
    std::vector<DrawItem> opaque, blended;
    MaterialTextures editedTextures;
    std::array<TextureRef, kTextureSlotCount> editedTextureRefs;
    bool editedTexturesValid = false;
    std::string lastKey;
    std::uint32_t lastKeyBits = 0;
    int drawCalls = 0;
    int culledDraws = 0; // draws of this frame outside the view frustum (not issued)
    int extraLightCount = 0; // enabled SceneDescription::extraLights, as the frame uniforms count them
    int gizmoSlot = -1;
    std::string lastDisplayError;
    std::vector<std::string> displayErrors;
    bool referenceIbl = false; // renderHdrOnly(..., true): REFERENCE_IBL programs
    bool hdrOnly = false;      // renderHdrOnly: no display pass
    // The frame being drawn writes display-encoded colour with this tonemapper (direct display);
    // empty: scene-linear HDR for the display pass.
    std::optional<Tonemapper> directTonemapper;
    bool directDisplayAllowed = true; // setDirectDisplay
    bool modelHasBlending = false;    // the model has a material with alpha mode BLEND
    // After a direct frame the HDR target does not hold it: the scene is kept so that an HDR read
    // (readHdrPixels, hdrTexture) can render it then.
    bool hdrStale = false;
    SceneDescription directScene;
    // The resolve wrote the displayed picture from the multisampled target: the resolved HDR
    // texture is made on the first HDR read instead, with this frame's background.
    bool resolvePending = false;
    BackgroundMode pendingBackground = BackgroundMode::Environment;

    int outputVariant() const { return directTonemapper ? 1 + int(*directTonemapper) : 0; }
    void addOutputDefines(ShaderDefines& d) const
    {
        if (directTonemapper) {
            d.emplace("DIRECT_DISPLAY", "1");
            d.emplace(tonemapperDefine(*directTonemapper), "1");
        }
    }

    GLuint pbrProgram(const ShaderKey& key)
    {
        const ShaderKey k = key.normalised();
        // The reference permutation is not a ShaderKey feature (no material selects it): top bit.
        // The extra-light count (0..3, a scene property, not a material's) takes bits 28-29.
        const int extras = k.has(ShaderFeature::UsePunctualLight) ? extraLightCount : 0;
        const std::uint64_t cacheKey = (k.bits() | (referenceIbl ? 0x80000000u : 0u) | (std::uint32_t(extras) << 28)) |
                                       (std::uint64_t(outputVariant()) << 32);
        auto it = pbrPrograms.find(cacheKey);
        if (it != pbrPrograms.end())
            return it->second;
        ShaderDefines defines = k.defines();
        if (referenceIbl)
            defines.emplace("REFERENCE_IBL", "1");
        if (extras > 0)
            defines.emplace("EXTRA_POINT_LIGHTS", std::to_string(extras));
        addOutputDefines(defines);
        const GLuint p = shaders.program({{GL_VERTEX_SHADER, "pbr/pbr.vert.glsl"},
                                          {GL_FRAGMENT_SHADER, "pbr/pbr.frag.glsl"}},
                                         defines);
        pbrPrograms.emplace(cacheKey, p);
        return p;
    }
    // The programs that show the background: the skybox (SkyboxFaces: the environment mode's
    // drawn from render/sky_faces.h), the multisample resolve of this many samples that composites it
    // (scene/sky_resolve.frag.glsl), or that resolve's sky alone for the pixels outside the frame's
    // coverage rectangle. One per background mode, all three built on first use so switching the
    // mode in the editor compiles nothing.
    enum class SkyProgram { Skybox, SkyboxFaces, Resolve, SkyOnly };
    GLuint backgroundProgram(bool useIbl, BackgroundMode mode, SkyProgram kind, int samples = 0)
    {
        const int resolveSamples = kind == SkyProgram::Resolve ? samples : 0;
        const auto key = [&](BackgroundMode m) {
            return std::uint64_t(useIbl) * 4u + std::uint64_t(m) + (std::uint64_t(kind) << 4) +
                   (std::uint64_t(resolveSamples) << 8) + (std::uint64_t(outputVariant()) << 32);
        };
        if (auto it = backgroundPrograms.find(key(mode)); it != backgroundPrograms.end())
            return it->second;
        for (const auto& [m, define] : {std::pair{BackgroundMode::Environment, "SKY_ENVIRONMENT"},
                                        std::pair{BackgroundMode::BlurredEnvironment, "SKY_BLURRED"},
                                        std::pair{BackgroundMode::SolidColor, "SKY_COLOUR"}}) {
            ShaderDefines d{{define, "1"}};
            if (useIbl)
                d.emplace("USE_IBL", "1");
            const bool skybox = kind == SkyProgram::Skybox || kind == SkyProgram::SkyboxFaces;
            if (useIbl && kind == SkyProgram::SkyboxFaces && m == BackgroundMode::Environment)
                d.emplace("SKY_FACES", "1");
            if (!skybox)
                d.emplace("RESOLVE_SAMPLES", std::to_string(resolveSamples));
            addOutputDefines(d);
            backgroundPrograms[key(m)] =
                skybox ? shaders.program({{GL_VERTEX_SHADER, "scene/skybox.vert.glsl"},
                                          {GL_FRAGMENT_SHADER, "scene/skybox.frag.glsl"}},
                                         d)
                       : shaders.program({{GL_VERTEX_SHADER, "scene/sky_resolve.vert.glsl"},
                                          {GL_FRAGMENT_SHADER, "scene/sky_resolve.frag.glsl"}},
                                         d);
        }
        return backgroundPrograms.at(key(mode));
    }

    GLuint gizmoProgram()
    {
        GLuint& p = gizmoPrograms[outputVariant()];
        if (!p) {
            ShaderDefines d;
            addOutputDefines(d);
            p = shaders.program({{GL_VERTEX_SHADER, "scene/gizmo.vert.glsl"}, {GL_FRAGMENT_SHADER, "scene/gizmo.frag.glsl"}},
                                d);
        }
        return p;
    }

    void bindEnvironment() const
    {
        const bool ibl = environment && environment->valid();
        glBindTextureUnit(kUnitIrradiance, ibl ? environment->irradiance.id() : blackCube.id());
        glBindTextureUnit(kUnitPrefiltered, ibl ? environment->prefiltered.id() : blackCube.id());
        glBindTextureUnit(kUnitEnvironment, ibl ? environment->environment.id() : blackCube.id());
        glBindTextureUnit(kUnitBrdfLut, brdfLut.texture());
    }

    FrameUniforms frameUniforms(const SceneDescription& scene, int width, int height) const;
    // The frame's draw lists, and its coverage rectangle.
    void buildDrawList(const SceneDescription& scene, const FrameUniforms& frame);
    void drawItems(const std::vector<DrawItem>& items);
    // Whether the display of this frame would be the display pass's fast path on one whole pane of
    // the frame's size (and the shortcuts are allowed): what both shortcuts below need.
    bool displayIsOneFastPane(const SceneDescription& scene, const RenderTarget& target) const;
    // Whether this frame can go to `target` with the display folded into the forward pass (the
    // target's own colour buffer is checked by plainDisplayAttachment).
    bool canDisplayDirectly(const SceneDescription& scene, const RenderTarget& target) const;
    // Whether the sky is composited by the resolve instead of drawn into the samples (every
    // multisampled frame but the reference mode's, whose alpha marks coverage).
    bool skyInResolve() const { return targets.samples() > 1 && !referenceIbl; }
    // What the frame's draws can cover (buildDrawList): a multisampled frame with the sky in the
    // resolve clears and resolves its samples only inside it.
    PixelRect coverage;
    bool coverageBounds = true; // setCoverageBounds()
    PixelRect viewportRect() const { return {0, 0, targets.width(), targets.height()}; }
    // One draw over the whole viewport when the coverage rectangle is all of it; otherwise `inside`
    // scissored to the rectangle (unless it is empty) and `outside` to each band around it.
    template <class Inside, class Outside>
    void drawSplitByCoverage(const Inside& inside, const Outside& outside)
    {
        const PixelRect all = viewportRect();
        if (coverage == all) {
            inside();
            ++drawCalls;
            return;
        }
        const auto scissored = [&](const PixelRect& r, const auto& draw) {
            if (r.empty())
                return;
            glScissor(r.x0, r.y0, r.x1 - r.x0, r.y1 - r.y0);
            draw();
            ++drawCalls;
        };
        glEnable(GL_SCISSOR_TEST);
        scissored(coverage, inside);
        for (const PixelRect& band : bandsAround(all, coverage))
            scissored(band, outside);
        glDisable(GL_SCISSOR_TEST);
    }
    // Whether the resolve can write this multisampled frame's displayed picture itself (blending
    // and every material are fine: the resolve is the same box filter either way).
    bool displayCanResolve(const SceneDescription& scene, const RenderTarget& target) const;
    // The multisample resolve with the sky composited behind the samples, into `framebuffer`: the
    // resolve texture (scene-linear) or, while directTonemapper is set, the caller's target.
    void resolveWithSky(GLuint framebuffer, BackgroundMode background);
    // The frame's scene-linear image into the resolve texture (no-op with 1 sample).
    void resolveHdr(BackgroundMode background);
    // Everything of a frame but the timer query and the stats: forward pass, sky, then the display
    // pass into `target` (none when its size is 0 or showDisplay is false), or all of it at once
    // when allowDirect and canDisplayDirectly.
    // Returns which shortcut the frame took.
    struct FramePath {
        bool direct = false;          // direct display
        bool displayResolved = false; // the resolve wrote the displayed picture
    };
    FramePath drawFrame(const SceneDescription& scene, const RenderTarget& target, bool showDisplay, bool allowDirect);
    // Makes the last frame's HDR image if the frame did not (direct display, displayed resolve).
    void ensureHdr();
};

FrameUniforms SceneRenderer::Impl::frameUniforms(const SceneDescription& scene, int width, int height) const
{
    FrameUniforms f;
    f.view = viewMatrix(scene.camera);
    f.projection = projectionMatrix(scene.camera, float(width) / float(std::max(height, 1)));
    f.viewProjection = f.projection * f.view;
    f.skyViewProjection = f.projection * glm::mat4(glm::mat3(f.view));
    f.skyInverseViewProjection = glm::inverse(f.skyViewProjection);
    // The environment is rotated by +angle about +Y; a world direction is looked up rotated back.
    f.environmentRotation =
        glm::rotate(glm::mat4(1.0f), glm::radians(-scene.environment.rotationDegrees), glm::vec3(0, 1, 0));
    f.cameraPosition = glm::vec4(cameraPosition(scene.camera), 1.0f);
    const int levels = environment && environment->valid() ? environment->prefilterLevels : 1;
    const float maxLod = float(std::max(levels - 1, 0));
    const float blur = std::clamp(scene.environment.backgroundBlurRoughness, 0.0f, 1.0f);
    f.environment = glm::vec4(std::exp2(scene.environment.exposureEV) * scene.environment.intensity, maxLod,
                              blur * maxLod, float(int(scene.environment.background)));
    f.backgroundColor = glm::vec4(scene.environment.backgroundColor, 1.0f);
    f.lightPosition = glm::vec4(scene.light.position, 1.0f);
    // A disabled first light still leaves the punctual loop on when extra lights are enabled.
    f.lightRadiance = scene.light.enabled ? glm::vec4(scene.light.color * scene.light.intensity, 0.0f) : glm::vec4(0.0f);
    int extra = 0;
    for (const PointLight& l : scene.extraLights) {
        if (!l.enabled || extra == kMaxExtraPointLights)
            continue;
        f.extraLightPosition[extra] = glm::vec4(l.position, 1.0f);
        f.extraLightRadiance[extra] = glm::vec4(l.color * l.intensity, 0.0f);
        ++extra;
    }
    f.extraLightCount = glm::vec4(float(extra), 0.0f, 0.0f, 0.0f);
    return f;
}

void SceneRenderer::Impl::buildDrawList(const SceneDescription& scene, const FrameUniforms& frame)
{
    const glm::vec3 eye(frame.cameraPosition);
    const glm::mat4& viewProjection = frame.viewProjection;
    ScreenCoverage cover(frame.view, frame.projection, targets.width(), targets.height());
    opaque.clear();
    blended.clear();
    culledDraws = 0;
    objects.begin();
    materials.begin();

    ShaderKey sceneKey;
    sceneKey.set(ShaderFeature::UseIbl, environment && environment->valid());
    const bool anyExtraLight =
        std::any_of(scene.extraLights.begin(), scene.extraLights.end(), [](const PointLight& l) { return l.enabled; });
    sceneKey.set(ShaderFeature::UsePunctualLight, scene.light.enabled || anyExtraLight);
    extraLightCount = std::min(int(std::count_if(scene.extraLights.begin(), scene.extraLights.end(),
                                                 [](const PointLight& l) { return l.enabled; })),
                               kMaxExtraPointLights);
    sceneKey.set(ShaderFeature::UseMultiScatter, scene.options.multiScatter);

    // The edited material: shared by the sphere, the plane and (when applied) the model.
    // Texture look-ups build cache keys (strings): only redo them when the material's maps changed.
    if (!editedTexturesValid || editedTextureRefs != scene.material.textures) {
        editedTextures = resolveMaterialTextures(scene.material, textures);
        editedTextureRefs = scene.material.textures;
        editedTexturesValid = true;
    }
    const MaterialUniforms editedUniforms = materialUniforms(scene.material);
    const int editedSlot = materials.add(&editedUniforms);
    const ShaderKey editedKey = materialKey(sceneKey, scene.material, editedTextures);

    const auto addObject = [&](const GpuMesh& mesh, const glm::mat4& world, const ShaderKey& key, int materialSlot,
                               const MaterialTextures* tex, bool cull, bool blend) {
        DrawItem item;
        item.mesh = &mesh;
        ShaderKey k = key;
        k.set(ShaderFeature::HasVertexTangents, mesh.hasTangents());
        // The program is made even for a culled draw, so turning the camera never compiles mid-drag.
        item.program = pbrProgram(k);
        const glm::mat4 clipFromLocal = viewProjection * world;
        if (boxOutsideFrustum(clipFromLocal, mesh.boundsMin(), mesh.boundsMax()) ||
            sphereOutsideFrustum(clipFromLocal, mesh.boundingCentre(), mesh.boundingRadius())) {
            ++culledDraws;
            return k;
        }
        cover.add(world, mesh.boundsMin(), mesh.boundsMax(), mesh.boundingCentre(), mesh.boundingRadius());
        ObjectUniforms o;
        o.model = world;
        o.normalMatrix = glm::mat4(normalMatrix(world));
        item.objectSlot = objects.add(&o);
        item.materialSlot = materialSlot;
        item.textures = tex;
        item.cullBackFaces = cull;
        // A mirroring transform turns counter-clockwise triangles clockwise on screen.
        item.frontFaceClockwise = glm::determinant(glm::mat3(world)) < 0.0f;
        item.blend = blend;
        (blend ? blended : opaque).push_back(item);
        return k;
    };

    ShaderKey shownKey = editedKey;
    if (scene.objects.showSphere)
        shownKey = addObject(sphere, toMatrix(scene.objects.sphereTransform), editedKey, editedSlot, &editedTextures,
                             true, false);
    if (scene.objects.showPlane) {
        const ShaderKey k = addObject(plane, toMatrix(scene.objects.planeTransform), editedKey, editedSlot,
                                      &editedTextures, true, false);
        if (!scene.objects.showSphere)
            shownKey = k;
    }
    if (scene.objects.showModel && modelGpu && model) {
        const glm::mat4 modelMatrix = toMatrix(scene.objects.modelTransform);
        const bool own = !scene.objects.applyMaterialToModel;
        const std::vector<int> blendOrder =
            own ? sortBlendInstances(*model, glm::vec3(glm::inverse(modelMatrix) * glm::vec4(eye, 1.0f)))
                : std::vector<int>{};
        const auto addInstance = [&](int i, bool blendPass) {
            const ModelInstance& inst = model->instances[size_t(i)];
            const GpuMesh& mesh = modelGpu->mesh(inst.primitive);
            const glm::mat4 world = modelMatrix * inst.world;
            if (!own) {
                addObject(mesh, world, editedKey, editedSlot, &editedTextures, true, false);
                return;
            }
            const ModelGpu::Material& mat = modelGpu->material(model->primitives[size_t(inst.primitive)].material);
            const bool isBlend = mat.alphaMode == AlphaMode::Blend;
            if (isBlend != blendPass)
                return;
            ShaderKey k = materialKey(sceneKey, mat.material, mat.textures);
            k.set(ShaderFeature::AlphaMask, mat.alphaMode == AlphaMode::Mask);
            k.set(ShaderFeature::AlphaBlend, isBlend);
            k.set(ShaderFeature::DoubleSided, mat.doubleSided);
            const int slot = materials.add(&mat.uniforms);
            addObject(mesh, world, k, slot, &mat.textures, !mat.doubleSided, isBlend);
        };
        for (int i = 0; i < int(model->instances.size()); ++i)
            addInstance(i, false);
        for (int i : blendOrder)
            addInstance(i, true);
    }
    gizmoSlot = -1;
    if (scene.light.enabled) {
        ObjectUniforms o;
        o.model = glm::scale(glm::translate(glm::mat4(1.0f), scene.light.position), glm::vec3(kGizmoRadius));
        const float peak = std::max({scene.light.color.r, scene.light.color.g, scene.light.color.b, 1e-4f});
        o.color = glm::vec4(scene.light.color / peak * kGizmoBrightness, 1.0f);
        gizmoSlot = objects.add(&o);
        cover.add(o.model, gizmo.boundsMin(), gizmo.boundsMax(), gizmo.boundingCentre(), gizmo.boundingRadius());
    }
    coverage = coverageBounds ? cover.rect() : viewportRect();
    if (shownKey.bits() != lastKeyBits || lastKey.empty()) {
        lastKey = shownKey.toString();
        lastKeyBits = shownKey.bits();
    }
    objects.upload();
    materials.upload();
}

void SceneRenderer::Impl::drawItems(const std::vector<DrawItem>& items)
{
    GLuint boundProgram = 0;
    const MaterialTextures* boundTextures = nullptr;
    int boundMaterial = -1;
    for (const DrawItem& item : items) {
        if (item.program != boundProgram) {
            glUseProgram(item.program);
            boundProgram = item.program;
        }
        if (item.textures != boundTextures) {
            bindMaterialTextures(*item.textures);
            boundTextures = item.textures;
        }
        if (item.materialSlot != boundMaterial) {
            materials.bind(kMaterialUniformBinding, item.materialSlot);
            boundMaterial = item.materialSlot;
        }
        objects.bind(kObjectUniformBinding, item.objectSlot);
        if (item.cullBackFaces)
            glEnable(GL_CULL_FACE);
        else
            glDisable(GL_CULL_FACE);
        glFrontFace(item.frontFaceClockwise ? GL_CW : GL_CCW);
        item.mesh->draw();
        ++drawCalls;
    }
    glFrontFace(GL_CCW);
}

SceneRenderer::SceneRenderer(ShaderLibrary& shaders) : m_impl(std::make_unique<Impl>(shaders))
{
    const auto alignment = std::size_t(uniformAlignment());
    m_impl->objects.init(sizeof(ObjectUniforms), alignment);
    m_impl->materials.init(sizeof(MaterialUniforms), alignment);
    glNamedBufferData(m_impl->frameUbo.id(), sizeof(FrameUniforms), nullptr, GL_DYNAMIC_DRAW);
    const GLuint hs = m_impl->heightSampler.id();
    glSamplerParameteri(hs, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glSamplerParameteri(hs, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glSamplerParameteri(hs, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glSamplerParameteri(hs, GL_TEXTURE_WRAP_T, GL_REPEAT);
    const GLuint sky = m_impl->skySampler.id();
    glSamplerParameteri(sky, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glSamplerParameteri(sky, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glSamplerParameteri(sky, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glSamplerParameteri(sky, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glSamplerParameteri(sky, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
    for (auto& q : m_impl->timers)
        q = gl::createQuery(GL_TIME_ELAPSED);
}

SceneRenderer::~SceneRenderer() = default;

void SceneRenderer::setEnvironment(std::shared_ptr<const EnvironmentMaps> environment)
{
    m_impl->environment = std::move(environment);
    m_impl->skyFaces.invalidate();
    ++m_resourceGeneration;
}

std::shared_ptr<const EnvironmentMaps> SceneRenderer::environment() const
{
    return m_impl->environment;
}

void SceneRenderer::setDirectDisplay(bool allowed)
{
    m_impl->directDisplayAllowed = allowed;
}

void SceneRenderer::setCoverageBounds(bool allowed)
{
    m_impl->coverageBounds = allowed;
}

void SceneRenderer::setModel(std::shared_ptr<const ModelData> model)
{
    m_impl->model = std::move(model);
    m_impl->modelGpu = m_impl->model ? std::make_unique<ModelGpu>(*m_impl->model) : nullptr;
    m_impl->modelHasBlending = false;
    if (m_impl->model)
        for (const ModelPrimitive& p : m_impl->model->primitives)
            if (m_impl->modelGpu->material(p.material).alphaMode == AlphaMode::Blend)
                m_impl->modelHasBlending = true;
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

bool SceneRenderer::Impl::displayIsOneFastPane(const SceneDescription& scene, const RenderTarget& target) const
{
    return directDisplayAllowed && target.width == targets.width() && target.height == targets.height() &&
           scene.compare.mode == CompareView::Mode::Off && DisplayPass::isFastPath(scene.display);
}

bool SceneRenderer::Impl::canDisplayDirectly(const SceneDescription& scene, const RenderTarget& target) const
{
    // The display pass's fast path, folded into the forward pass, gives the same picture in an 8-bit
    // target: the HDR target only adds a half-float rounding (at most one 8-bit step, where a value
    // sits on a rounding boundary). Blending composites in scene-linear light and MSAA resolves
    // there, so both keep the HDR target.
    return displayIsOneFastPane(scene, target) && !hdrOnly && !referenceIbl && targets.samples() == 1 &&
           !modelHasBlending;
}

bool SceneRenderer::Impl::displayCanResolve(const SceneDescription& scene, const RenderTarget& target) const
{
    return displayIsOneFastPane(scene, target) && skyInResolve();
}

void SceneRenderer::Impl::resolveWithSky(GLuint framebuffer, BackgroundMode background)
{
    gl::beginFullScreenPass(framebuffer, targets.width(), targets.height());
    glDisable(GL_SCISSOR_TEST);
    // An HDR read may come after other renderers used the shared bindings.
    glBindBufferBase(GL_UNIFORM_BUFFER, kFrameUniformBinding, frameUbo.id());
    bindEnvironment();
    glBindSampler(kUnitEnvironment, skySampler.id());
    glBindImageTexture(0, targets.multisampleTexture(), 0, GL_FALSE, 0, GL_READ_ONLY, GL_RGBA16F);
    glBindVertexArray(emptyVao.id());
    const bool useIbl = environment && environment->valid();
    // Both programs now, even while the rectangle is the whole frame: a camera move that uncovers
    // sky must not compile one mid-drag.
    const GLuint resolve = backgroundProgram(useIbl, background, SkyProgram::Resolve, targets.samples());
    const GLuint skyOnly = backgroundProgram(useIbl, background, SkyProgram::SkyOnly);
    // The samples inside the coverage rectangle, the sky alone in the bands around it.
    drawSplitByCoverage(
        [&] {
            glUseProgram(resolve);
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

void SceneRenderer::Impl::resolveHdr(BackgroundMode background)
{
    if (skyInResolve())
        resolveWithSky(targets.resolvedFramebuffer(), background);
    else
        targets.resolve();
}

SceneRenderer::Impl::FramePath SceneRenderer::Impl::drawFrame(const SceneDescription& scene, const RenderTarget& target,
                                                              bool showDisplay, bool allowDirect)
{
    drawCalls = 0;
    hdrStale = false;
    resolvePending = false;
    targets.ensure(target.width, target.height, scene.options.msaaSamples);
    GLuint framebuffer = 0;
    if (allowDirect && showDisplay && canDisplayDirectly(scene, target))
        if (const auto colour = plainDisplayAttachment(target.framebuffer, target.width, target.height))
            framebuffer = targets.directFramebuffer(*colour);
    const bool direct = framebuffer != 0;
    if (!direct)
        framebuffer = targets.drawFramebuffer();
    directTonemapper = direct ? std::optional(scene.display.tonemapper) : std::nullopt;
    FrameUniforms frame = frameUniforms(scene, targets.width(), targets.height());
    frame.display = glm::vec4(tonemap::exposureScale(scene.display.exposureEV), scene.display.whitePoint, 0.0f, 0.0f);
    // A direct frame's skybox gets the exposure in its scales (exposedSceneOutput()): per sky pixel,
    // on llvmpipe, every uniform read and product costs (measured: docs/performance.md).
    const float skyExposure = direct ? frame.display.x : 1.0f;
    frame.sky = glm::vec4(frame.environment.x * skyExposure, skyExposure, 0.0f, 0.0f);
    glNamedBufferSubData(frameUbo.id(), 0, sizeof(FrameUniforms), &frame);
    glBindBufferBase(GL_UNIFORM_BUFFER, kFrameUniformBinding, frameUbo.id());
    buildDrawList(scene, frame);

    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    glViewport(0, 0, targets.width(), targets.height());
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_BLEND);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_TRUE);
    // With the sky composited by the resolve, alpha 0 marks samples no surface covers.
    const bool skyResolves = skyInResolve();
    const float clearColor[4] = {0.0f, 0.0f, 0.0f, skyResolves ? 0.0f : 1.0f};
    const float clearDepth = 1.0f;
    if (skyResolves && coverage != viewportRect()) {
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

    drawItems(opaque);

    // Light gizmo: opaque, so it goes before the sky and the transparent pass.
    if (gizmoSlot >= 0) {
        glUseProgram(gizmoProgram());
        objects.bind(kObjectUniformBinding, gizmoSlot);
        glEnable(GL_CULL_FACE);
        gizmo.draw();
        ++drawCalls;
    }

    // Sky at infinity: z = w gives depth 1, drawn where nothing else is (LEQUAL), no depth writes.
    // Multisampled frames composite it in the resolve instead.
    glDepthMask(GL_FALSE);
    if (!skyResolves) {
        const bool useIbl = environment && environment->valid();
        // The program set follows whether the environment has faces, not the mode, so that switching
        // the background mode still compiles nothing.
        const GLuint faces = useIbl ? skyFaces.ensure(environment.get(), shaders) : 0;
        const bool drawFaces = faces && scene.environment.background == BackgroundMode::Environment;
        glDepthFunc(GL_LEQUAL);
        glDisable(GL_CULL_FACE);
        glUseProgram(backgroundProgram(useIbl, scene.environment.background,
                                       faces ? SkyProgram::SkyboxFaces : SkyProgram::Skybox));
        if (drawFaces) {
            glBindTextureUnit(kUnitEnvironment, faces);
            glBindVertexArray(emptyVao.id());
        }
        const auto drawSky = [&] {
            if (drawFaces)
                glDrawArrays(GL_TRIANGLES, 0, 36);
            else
                skybox.draw();
        };
        // The sky reads mip 0 only: a sampler without mipmapping spares llvmpipe the per-pixel LOD
        // and two-level filter code of the cube's own LINEAR_MIPMAP_LINEAR state (same texels).
        glBindSampler(kUnitEnvironment, skySampler.id());
        // Outside the coverage rectangle no surface drew: the sky needs no depth test there.
        drawSplitByCoverage(drawSky, [&] {
            glDisable(GL_DEPTH_TEST);
            drawSky();
        });
        glEnable(GL_DEPTH_TEST);
        glBindSampler(kUnitEnvironment, 0);
        glDepthFunc(GL_LESS);
    }

    if (!blended.empty()) {
        glEnable(GL_BLEND);
        glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA); // the shader writes premultiplied colour
        drawItems(blended);
        glDisable(GL_BLEND);
    }
    glDepthMask(GL_TRUE);
    const bool displayResolves = !direct && showDisplay && target.width > 0 && displayCanResolve(scene, target);
    if (!direct && !displayResolves)
        resolveHdr(scene.environment.background);
    glBindSampler(kUnitHeight, 0); // unit 3 may be an OCIO LUT unit of the display pass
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
    } else if (displayResolves) {
        // The resolve ends with the display pass's fast path (sceneOutput()) into the caller's target.
        directTonemapper = scene.display.tonemapper;
        resolveWithSky(target.framebuffer, scene.environment.background);
        resolvePending = true;
        pendingBackground = scene.environment.background;
    } else if (showDisplay && target.width > 0 && target.height > 0) {
        // Exposure, tonemapper and encoding into the caller's framebuffer (a size mismatch is the
        // display pass's to handle). A comparison (scene.compare) re-runs only the display pass per
        // pane on the same HDR texture; with it off, comparePanes() is the one whole-target pane.
        display.drawPanes(targets.resolvedTexture(), target.framebuffer, target.width, target.height,
                          comparePanes(scene));
    }
    directTonemapper.reset();
    return {direct, resolvePending};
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
        drawFrame(directScene, RenderTarget{0, targets.width(), targets.height()}, false, false);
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
    const int slot = int(d.frameIndex % kTimerQueries);
    glBeginQuery(GL_TIME_ELAPSED, d.timers[size_t(slot)].id());

    const Impl::FramePath path = d.drawFrame(scene, target, !d.hdrOnly, true);
    if (!d.display.lastError().empty() && d.display.lastError() != d.lastDisplayError) {
        d.lastDisplayError = d.display.lastError();
        d.displayErrors.push_back("display: " + d.lastDisplayError);
    }

    glEndQuery(GL_TIME_ELAPSED);
    d.timerPending[size_t(slot)] = true;
    // A frame that compiled programs measures the compiler, not the frame (and llvmpipe returns
    // nonsense, ~1e12 ns, for the first frame of a context): its result is read but not reported.
    d.timerCompiled[size_t(slot)] = d.shaders.compiledProgramCount() != programsBefore;
    // Read the oldest query that has finished; never wait for the GPU.
    const int oldest = int((d.frameIndex + 1) % kTimerQueries);
    if (d.timerPending[size_t(oldest)]) {
        GLint available = 0;
        glGetQueryObjectiv(d.timers[size_t(oldest)].id(), GL_QUERY_RESULT_AVAILABLE, &available);
        if (available) {
            GLuint64 ns = 0;
            glGetQueryObjectui64v(d.timers[size_t(oldest)].id(), GL_QUERY_RESULT, &ns);
            if (!d.timerCompiled[size_t(oldest)])
                m_stats.gpuMs = double(ns) * 1e-6;
            d.timerPending[size_t(oldest)] = false;
        }
    }
    ++d.frameIndex;
    m_stats.drawCalls = d.drawCalls;
    m_stats.culledDraws = d.culledDraws;
    m_stats.directDisplay = path.direct;
    m_stats.displayResolved = path.displayResolved;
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
    if (w <= 0 || h <= 0 || !m_impl->targets.resolvedTexture())
        return {};
    std::vector<float> gl(size_t(w) * size_t(h) * 3);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glGetTextureImage(m_impl->targets.resolvedTexture(), 0, GL_RGB, GL_FLOAT, GLsizei(gl.size() * sizeof(float)),
                      gl.data());
    // GL's row 0 is the bottom; the contract is rows from the top.
    std::vector<float> out(gl.size());
    const size_t row = size_t(w) * 3;
    for (int y = 0; y < h; ++y)
        std::memcpy(out.data() + size_t(y) * row, gl.data() + size_t(h - 1 - y) * row, row * sizeof(float));
    return out;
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
