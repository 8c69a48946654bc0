#include "bench/bench_tutorial.h"

#include "geometry/primitives.h"
#include "ibl/brdf_lut.h"
#include "render/gpu_uniforms.h"
#include "scene/camera.h"
#include "render/gpu_mesh.h"
#include "scene/transform.h"

#include <algorithm>

namespace lookbench::bench {
namespace {

using render::FrameUniforms;
using render::MaterialUniforms;
using render::ObjectUniforms;


// The tutorial's 512^2 RG16F LUT, filled from our embedded table (nearest texel): its values do
// not change what a lookup costs, its size and format might.
gl::Texture tutorialBrdfLut()
{
    constexpr int kSize = 512;
    int size = 0;
    const std::vector<float>& table = BrdfLut::table(&size);
    std::vector<float> texels(size_t(kSize) * kSize * 2);
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x)
            for (int c = 0; c < 2; ++c)
                texels[(size_t(y) * kSize + size_t(x)) * 2 + size_t(c)] =
                    table[(size_t(y * size / kSize) * size_t(size) + size_t(x * size / kSize)) * 2 + size_t(c)];
    gl::Texture lut = gl::createTexture(GL_TEXTURE_2D);
    glTextureStorage2D(lut.id(), 1, GL_RG16F, kSize, kSize);
    glTextureSubImage2D(lut.id(), 0, 0, 0, kSize, kSize, GL_RG, GL_FLOAT, texels.data());
    glTextureParameteri(lut.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTextureParameteri(lut.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTextureParameteri(lut.id(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTextureParameteri(lut.id(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    return lut;
}

// A copy of `cube` (every level) in the tutorial's GL_RGB16F, with its LINEAR_MIPMAP_LINEAR filtering
// when it has mips: what its lookups cost depends on the format, so the copy keeps it.
gl::Texture tutorialCube(GLuint cube)
{
    GLint size = 0, levels = 0;
    glGetTextureLevelParameteriv(cube, 0, GL_TEXTURE_WIDTH, &size);
    glGetTextureParameteriv(cube, GL_TEXTURE_IMMUTABLE_LEVELS, &levels);
    gl::Texture copy = gl::createTexture(GL_TEXTURE_CUBE_MAP);
    glTextureStorage2D(copy.id(), levels, GL_RGB16F, size, size);
    std::vector<float> texels;
    for (int level = 0; level < levels; ++level) {
        const int s = std::max(size >> level, 1);
        texels.resize(size_t(s) * size_t(s) * 6 * 3);
        glGetTextureImage(cube, level, GL_RGB, GL_FLOAT, GLsizei(texels.size() * sizeof(float)), texels.data());
        glTextureSubImage3D(copy.id(), level, 0, 0, 0, s, s, 6, GL_RGB, GL_FLOAT, texels.data());
    }
    glTextureParameteri(copy.id(), GL_TEXTURE_MIN_FILTER, levels > 1 ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR);
    glTextureParameteri(copy.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    for (GLenum wrap : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R})
        glTextureParameteri(copy.id(), wrap, GL_CLAMP_TO_EDGE);
    return copy;
}

gl::Buffer uniformBuffer(const void* data, size_t bytes, GLbitfield flags = 0)
{
    gl::Buffer b = gl::createBuffer();
    glNamedBufferStorage(b.id(), GLsizeiptr(bytes), data, flags);
    return b;
}

// A window's framebuffer: RGBA8 + depth/stencil, multisampled when samples > 1 and then resolved
// into `resolved` (the swap's implicit resolve).
struct TutorialTarget {
    TutorialTarget(int width, int height, int samples) : resolved(width, height), w(width), h(height)
    {
        if (samples > 1) {
            msaaColour = gl::createRenderbuffer();
            glNamedRenderbufferStorageMultisample(msaaColour.id(), samples, GL_RGBA8, width, height);
            msaaFbo = gl::createFramebuffer();
            glNamedFramebufferRenderbuffer(msaaFbo.id(), GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, msaaColour.id());
        }
        depth = gl::createRenderbuffer();
        if (samples > 1)
            glNamedRenderbufferStorageMultisample(depth.id(), samples, GL_DEPTH24_STENCIL8, width, height);
        else
            glNamedRenderbufferStorage(depth.id(), GL_DEPTH24_STENCIL8, width, height);
        glNamedFramebufferRenderbuffer(drawFbo(), GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, depth.id());
        if (glCheckNamedFramebufferStatus(drawFbo(), GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
            throw std::runtime_error("bench: tutorial framebuffer incomplete");
    }
    GLuint drawFbo() const { return msaaFbo.id() ? msaaFbo.id() : resolved.fbo.id(); }
    void resolve() const
    {
        if (msaaFbo.id())
            glBlitNamedFramebuffer(msaaFbo.id(), resolved.fbo.id(), 0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT,
                                   GL_NEAREST);
    }
    OffscreenTarget resolved;
    gl::Renderbuffer msaaColour, depth;
    gl::Framebuffer msaaFbo;
    int w, h;
};

class TutorialGridFrame {
  public:
    TutorialGridFrame(ShaderLibrary& shaders, IblBaker& baker, const HdrImage& image)
        : m_sphere(makeUvSphere(1.0f, 64, 64)), m_skybox(makeSkyboxCube()), m_lut(tutorialBrdfLut())
    {
        BakeSettings tutorialSizes;
        tutorialSizes.cubeSize = 512;
        tutorialSizes.prefilterSize = 128;
        tutorialSizes.prefilterLevels = 5;
        tutorialSizes.irradianceSize = 32;
        const EnvironmentMaps maps = baker.bake(image, tutorialSizes);
        m_environment = tutorialCube(maps.environment.id());
        m_irradiance = tutorialCube(maps.irradiance.id());
        m_prefiltered = tutorialCube(maps.prefiltered.id());
        m_pbr = shaders.program(
            {{GL_VERTEX_SHADER, "pbr/pbr.vert.glsl"}, {GL_FRAGMENT_SHADER, "bench/tutorial_pbr.frag.glsl"}});
        m_background = shaders.program({{GL_VERTEX_SHADER, "scene/skybox.vert.glsl"},
                                        {GL_FRAGMENT_SHADER, "bench/tutorial_background.frag.glsl"}});
        // Scene (c) exactly as ours draws it: the same grid, camera and lights.
        const BenchSceneSetup setup = makeBenchScene(BenchScene::SphereGrid, {}, 16.0f / 9.0f);
        m_scene = setup.scene;
        for (const ModelInstance& inst : setup.model->instances) {
            ObjectUniforms o;
            o.model = inst.world;
            o.normalMatrix = glm::mat4(normalMatrix(inst.world));
            m_objects.push_back(uniformBuffer(&o, sizeof o));
            const ModelMaterial& mat =
                setup.model->materials[size_t(setup.model->primitives[size_t(inst.primitive)].material)];
            MaterialUniforms u;
            u.baseColorFactor = glm::vec4(mat.material.baseColor, 1.0f);
            u.surface = glm::vec4(mat.material.metallic, mat.material.roughness, 1.0f, 1.0f);
            u.uvTransform = glm::vec4(1.0f, 1.0f, 0.0f, 0.0f);
            m_materials.push_back(uniformBuffer(&u, sizeof u));
        }
    }

    void render(const TutorialTarget& t)
    {
        FrameUniforms f;
        f.view = viewMatrix(m_scene.camera);
        f.projection = projectionMatrix(m_scene.camera, float(t.w) / float(t.h));
        f.viewProjection = f.projection * f.view;
        f.skyViewProjection = f.projection * glm::mat4(glm::mat3(f.view));
        f.cameraPosition = glm::vec4(cameraPosition(m_scene.camera), 1.0f);
        f.lightPosition = glm::vec4(m_scene.light.position, 1.0f);
        f.lightRadiance = glm::vec4(m_scene.light.color * m_scene.light.intensity, 0.0f);
        for (size_t i = 0; i < m_scene.extraLights.size() && i < 3; ++i) {
            f.extraLightPosition[i] = glm::vec4(m_scene.extraLights[i].position, 1.0f);
            f.extraLightRadiance[i] = glm::vec4(m_scene.extraLights[i].color * m_scene.extraLights[i].intensity, 0.0f);
        }
        glNamedBufferSubData(m_frame.id(), 0, sizeof f, &f);

        glBindFramebuffer(GL_FRAMEBUFFER, t.drawFbo());
        glViewport(0, 0, t.w, t.h);
        glClearColor(0.2f, 0.3f, 0.3f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_LEQUAL);
        glDepthMask(GL_TRUE);
        glDisable(GL_CULL_FACE);
        glDisable(GL_BLEND);
        glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
        glBindBufferBase(GL_UNIFORM_BUFFER, render::kFrameUniformBinding, m_frame.id());
        glBindTextureUnit(render::kUnitIrradiance, m_irradiance.id());
        glBindTextureUnit(render::kUnitPrefiltered, m_prefiltered.id());
        glBindTextureUnit(render::kUnitBrdfLut, m_lut.id());
        glBindTextureUnit(render::kUnitEnvironment, m_environment.id());
        glUseProgram(m_pbr);
        for (size_t i = 0; i < m_objects.size(); ++i) {
            glBindBufferBase(GL_UNIFORM_BUFFER, render::kObjectUniformBinding, m_objects[i].id());
            glBindBufferBase(GL_UNIFORM_BUFFER, render::kMaterialUniformBinding, m_materials[i].id());
            m_sphere.draw();
        }
        glUseProgram(m_background);
        m_skybox.draw();
        t.resolve();
        glUseProgram(0);
        glBindVertexArray(0);
        glDisable(GL_DEPTH_TEST);
        glDepthFunc(GL_LESS);
    }

  private:
    GpuMesh m_sphere, m_skybox;
    gl::Texture m_lut;
    gl::Texture m_environment, m_irradiance, m_prefiltered;
    GLuint m_pbr = 0, m_background = 0;
    SceneDescription m_scene;
    gl::Buffer m_frame = uniformBuffer(nullptr, sizeof(FrameUniforms), GL_DYNAMIC_STORAGE_BIT);
    std::vector<gl::Buffer> m_objects, m_materials;
};

} // namespace

nlohmann::json benchTutorialFrames(ShaderLibrary& shaders, IblBaker& baker, const HdrImage& image,
                                   std::shared_ptr<const EnvironmentMaps> env, const BenchSceneSetup& grid,
                                   const std::vector<std::pair<int, int>>& sizes, int frames)
{
    TutorialGridFrame tutorial(shaders, baker, image);
    SceneRenderer renderer(shaders);
    renderer.setEnvironment(std::move(env));
    renderer.setModel(grid.model);
    nlohmann::json out = nlohmann::json::array();
    for (const auto& [w, h] : sizes)
        for (int msaa : {1, 4}) {
            const TutorialTarget target(w, h, msaa);
            const OffscreenTarget ours(w, h);
            SceneDescription scene = grid.scene;
            scene.options.msaaSamples = msaa;
            const PairedTiming t =
                timePairs([&] { tutorial.render(target); }, [&] { renderer.render(scene, ours.target); }, frames);
            out.push_back({{"scene", "tutorial_grid_7x7"},
                           {"size", std::to_string(w) + "x" + std::to_string(h)},
                           {"msaa", msaa},
                           {"wallMs", toJson(t.firstMs)},
                           {"grid7x7WallMs", toJson(t.secondMs)},
                           {"grid7x7OverTutorial", t.secondOverFirst}});
        }
    return out;
}

} // namespace lookbench::bench
