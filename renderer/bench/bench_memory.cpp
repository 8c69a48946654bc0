// GPU memory of the bench's textures, from GL's own level sizes where the texture is ours to query.
#include "bench/bench_parts.h"
#include "bench/bench_shaders.h"

#include "ibl/brdf_lut.h"
#include "render/sky_faces.h"

namespace lookbench::bench {

size_t textureBytes(GLuint texture, GLenum target)
{
    if (!texture)
        return 0;
    GLint levels = 0;
    glGetTextureParameteriv(texture, GL_TEXTURE_IMMUTABLE_LEVELS, &levels);
    const size_t faces = target == GL_TEXTURE_CUBE_MAP ? 6 : 1;
    size_t bytes = 0;
    for (GLint level = 0; level < std::max(levels, 1); ++level) {
        GLint w = 0, h = 0, bits = 0;
        glGetTextureLevelParameteriv(texture, level, GL_TEXTURE_WIDTH, &w);
        glGetTextureLevelParameteriv(texture, level, GL_TEXTURE_HEIGHT, &h);
        for (GLenum component : {GL_TEXTURE_RED_SIZE, GL_TEXTURE_GREEN_SIZE, GL_TEXTURE_BLUE_SIZE,
                                 GL_TEXTURE_ALPHA_SIZE, GL_TEXTURE_DEPTH_SIZE}) {
            GLint b = 0;
            glGetTextureLevelParameteriv(texture, level, component, &b);
            bits += b;
        }
        bytes += size_t(w) * size_t(h) * size_t(bits) / 8 * faces;
    }
    return bytes;
}

nlohmann::json gpuMemory(const EnvironmentMaps& env, const std::vector<std::pair<int, int>>& sizes, int msaa,
                         const std::vector<BenchSceneSetup>& scenes)
{
    const size_t environment = textureBytes(env.environment.id(), GL_TEXTURE_CUBE_MAP);
    const size_t prefiltered = textureBytes(env.prefiltered.id(), GL_TEXTURE_CUBE_MAP);
    const size_t irradiance = textureBytes(env.irradiance.id(), GL_TEXTURE_CUBE_MAP);
    // Held by a renderer once it drew a 1-sample frame of the environment's sky.
    const size_t skyFaces = render::SkyFaces::bytesFor(env.environmentSize);
    BrdfLut lut;
    const size_t lutBytes = textureBytes(lut.texture(), GL_TEXTURE_2D);
    nlohmann::json targets = nlohmann::json::object();
    size_t largestTargets = 0;
    for (const auto& [w, h] : sizes) {
        // The renderer's targets (render/render_targets.h): RGBA16F colour + 32F depth per sample,
        // an RGBA16F resolve texture (with its own 32F depth at 1 sample), and the RGBA8 window.
        const size_t pixels = size_t(w) * size_t(h);
        const size_t bytes = pixels * (size_t(msaa) * (8 + 4) + 8 + (msaa > 1 ? 0 : 4) + 4);
        targets[std::to_string(w) + "x" + std::to_string(h)] = bytes;
        largestTargets = std::max(largestTargets, bytes);
    }
    nlohmann::json models = nlohmann::json::object();
    size_t largestModel = 0;
    for (const BenchSceneSetup& s : scenes)
        if (s.model) {
            models[s.model->path] = s.model->gpuBytesEstimate();
            largestModel = std::max(largestModel, s.model->gpuBytesEstimate());
        }
    const size_t ibl = environment + prefiltered + irradiance + lutBytes + skyFaces;
    return {{"environmentBytes", environment},
            {"prefilteredBytes", prefiltered},
            {"irradianceBytes", irradiance},
            {"brdfLutBytes", lutBytes},
            {"skyFacesBytes", skyFaces},
            {"iblTotalBytes", ibl},
            {"renderTargetBytes", targets},
            {"renderTargetMsaa", msaa},
            {"modelBytes", models},
            // What the largest scene holds at once: IBL + its model + the largest targets.
            {"largestSceneTotalBytes", ibl + largestModel + largestTargets}};
}

nlohmann::json benchShaderCompile(const std::vector<BenchSceneSetup>& scenes,
                                  std::shared_ptr<const EnvironmentMaps> env)
{
    nlohmann::json rows = nlohmann::json::array();
    double totalMs = 0.0;
    for (const BenchSceneSetup& setup : scenes) {
        // A fresh library per scene: every program the scene needs is compiled from cold.
        ShaderLibrary shaders;
        SceneRenderer renderer(shaders);
        renderer.setEnvironment(env);
        renderer.setModel(setup.model);
        OffscreenTarget out(256, 256);
        const size_t programsBefore = shaders.compiledProgramCount();
        const double compileBefore = shaders.compileMilliseconds();
        const double firstMs = fencedMs([&] { renderer.render(setup.scene, out.target); });
        const double secondMs = fencedMs([&] { renderer.render(setup.scene, out.target); });
        const double compileMs = shaders.compileMilliseconds() - compileBefore;
        totalMs += compileMs;
        rows.push_back({{"shaderKey", renderer.lastFrame().shaderKey},
                        {"programsCompiled", int(shaders.compiledProgramCount() - programsBefore)},
                        {"compileLinkMs", compileMs},
                        // The first draw of a new program also pays llvmpipe's JIT of its draw state.
                        {"firstFrameMs", firstMs},
                        {"secondFrameMs", secondMs}});
    }
    return {{"permutations", rows}, {"totalCompileLinkMs", totalMs}};
}

} // namespace lookbench::bench
