// Frame-time sections of `lookbench bench`: the four scenes at each size, pay-only-for-what-is-used
// features, what an edit costs, and the stiff cases.
#include "bench/bench_parts.h"

#include "display/display_image.h"
#include "scene/camera.h"
#include "render/shader_key.h"

#include <algorithm>
#include <cmath>
#include <ctime>
#include <filesystem>

#include <glm/gtc/constants.hpp>

namespace lookbench::bench {
namespace {

// The renderer's GL_TIME_ELAPSED result lags (it never stalls on the query), so the first frames
// after a change report an older frame: these are rendered and not counted.
constexpr int kWarmupFrames = 3;

std::string sizeName(int w, int h) { return std::to_string(w) + "x" + std::to_string(h); }

} // namespace

double processCpuMs()
{
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return double(t.tv_sec) * 1e3 + double(t.tv_nsec) * 1e-6;
}

FrameTiming timeFrames(SceneRenderer& renderer, const BenchSceneSetup& setup, int width, int height, int frames,
                       bool checkPixels)
{
    OffscreenTarget out(width, height);
    renderer.setModel(setup.model);
    FrameTiming t;
    std::vector<double> wall, gpu, cpu;
    for (int i = 0; i < kWarmupFrames + frames; ++i) {
        const double cpuBefore = processCpuMs();
        const double ms = fencedMs([&] { renderer.render(setup.scene, out.target); });
        const double cpuAfter = processCpuMs();
        if (i == 0)
            t.firstFrameMs = ms;
        if (i >= kWarmupFrames) {
            wall.push_back(ms);
            gpu.push_back(renderer.lastFrame().gpuMs);
            cpu.push_back(cpuAfter - cpuBefore);
        }
    }
    t.wallMs = summarize(wall);
    t.gpuMs = summarize(gpu);
    t.cpuMs = summarize(cpu);
    t.drawCalls = renderer.lastFrame().drawCalls;
    t.culledDraws = renderer.lastFrame().culledDraws;
    t.coveredFraction = renderer.lastFrame().coveredFraction;
    t.directDisplay = renderer.lastFrame().directDisplay;
    t.displayResolved = renderer.lastFrame().displayResolved;
    t.shaderKey = renderer.lastFrame().shaderKey;
    if (checkPixels) {
        int w = 0, h = 0;
        for (float v : renderer.readHdrPixels(&w, &h)) {
            if (!std::isfinite(v))
                t.finite = false;
            else
                t.maxValue = std::max(t.maxValue, v);
        }
    }
    return t;
}

nlohmann::json toJson(const FrameTiming& t)
{
    return {{"wallMs", toJson(t.wallMs)}, {"gpuMs", toJson(t.gpuMs)}, {"cpuMs", toJson(t.cpuMs)}, {"firstFrameMs", t.firstFrameMs},
            {"drawCalls", t.drawCalls}, {"culledDraws", t.culledDraws}, {"directDisplay", t.directDisplay},
            {"displayResolved", t.displayResolved}, {"coveredFraction", t.coveredFraction},
            {"shaderKey", t.shaderKey}};
}

nlohmann::json benchFrames(ShaderLibrary& shaders, std::shared_ptr<const EnvironmentMaps> env,
                           const std::vector<BenchSceneSetup>& scenes, const std::vector<BenchScene>& kinds,
                           const std::vector<std::pair<int, int>>& sizes, int frames)
{
    nlohmann::json out = nlohmann::json::array();
    for (size_t i = 0; i < scenes.size(); ++i)
        for (const auto& [w, h] : sizes)
            // 1 sample as the tutorial's 56 ms figure, 4 as its 160 ms figure and our default.
            for (int msaa : {1, 4}) {
                SceneRenderer renderer(shaders);
                renderer.setEnvironment(env);
                BenchSceneSetup setup = scenes[i];
                setup.scene.options.msaaSamples = msaa;
                if (kinds[i] == BenchScene::MillionTriangles)
                    frameBounds(setup.scene.camera, setup.model->boundsMin, setup.model->boundsMax, float(w) / float(h));
                nlohmann::json j = toJson(timeFrames(renderer, setup, w, h, frames));
                j["scene"] = benchSceneName(kinds[i]);
                j["size"] = sizeName(w, h);
                j["msaa"] = msaa;
                out.push_back(j);
            }
    return out;
}

PairedTiming timePairs(const std::function<void()>& first, const std::function<void()>& second, int frames)
{
    std::vector<double> firstMs, secondMs, ratios;
    for (int i = 0; i < kWarmupFrames + frames; ++i) {
        const double a = fencedMs(first);
        const double b = fencedMs(second);
        if (i >= kWarmupFrames) {
            firstMs.push_back(a);
            secondMs.push_back(b);
            ratios.push_back(b / a);
        }
    }
    return {summarize(firstMs), summarize(secondMs), summarize(ratios).median};
}

nlohmann::json benchSphereVsGrid(ShaderLibrary& shaders, std::shared_ptr<const EnvironmentMaps> env,
                                 const BenchSceneSetup& sphere, const BenchSceneSetup& grid,
                                 const std::vector<std::pair<int, int>>& sizes, int frames)
{
    SceneRenderer a(shaders), c(shaders);
    a.setEnvironment(env);
    c.setEnvironment(std::move(env));
    a.setModel(sphere.model);
    c.setModel(grid.model);
    nlohmann::json out = nlohmann::json::array();
    for (const auto& [w, h] : sizes)
        for (int msaa : {1, 4}) {
            const OffscreenTarget target(w, h);
            SceneDescription sphereScene = sphere.scene, gridScene = grid.scene;
            sphereScene.options.msaaSamples = gridScene.options.msaaSamples = msaa;
            const PairedTiming t = timePairs([&] { a.render(sphereScene, target.target); },
                                             [&] { c.render(gridScene, target.target); }, frames);
            out.push_back({{"size", sizeName(w, h)},
                           {"msaa", msaa},
                           {"sphereWallMs", toJson(t.firstMs)},
                           {"gridWallMs", toJson(t.secondMs)},
                           {"gridOverSphere", t.secondOverFirst}});
        }
    return out;
}

nlohmann::json benchDisplayPaths(ShaderLibrary& shaders, std::shared_ptr<const EnvironmentMaps> env,
                                 const std::vector<BenchSceneSetup>& scenes, const std::vector<BenchScene>& kinds,
                                 const std::vector<std::pair<int, int>>& sizes, int frames)
{
    nlohmann::json out = nlohmann::json::array();
    for (BenchScene kind : {BenchScene::Sphere, BenchScene::SphereGrid}) {
        const auto at = std::find(kinds.begin(), kinds.end(), kind) - kinds.begin();
        const BenchSceneSetup& setup = scenes[size_t(at)];
        SceneRenderer shortcut(shaders), hdrPath(shaders);
        for (SceneRenderer* r : {&shortcut, &hdrPath}) {
            r->setEnvironment(env);
            r->setModel(setup.model);
        }
        hdrPath.setDirectDisplay(false);
        for (const auto& [w, h] : sizes)
            for (int msaa : {1, 4}) {
                SceneDescription scene = setup.scene;
                scene.options.msaaSamples = msaa;
                const OffscreenTarget target(w, h);
                const PairedTiming t = timePairs([&] { hdrPath.render(scene, target.target); },
                                                 [&] { shortcut.render(scene, target.target); }, frames);
                const FrameStats& s = shortcut.lastFrame();
                out.push_back({{"scene", benchSceneName(kind)},
                               {"size", sizeName(w, h)},
                               {"msaa", msaa},
                               {"shortcut", s.directDisplay     ? "direct display"
                                            : s.displayResolved ? "resolve displays"
                                                                : "none"},
                               {"hdrPathWallMs", toJson(t.firstMs)},
                               {"shortcutWallMs", toJson(t.secondMs)},
                               {"shortcutOverHdrPath", t.secondOverFirst}});
            }
    }
    return out;
}

nlohmann::json benchFeatures(ShaderLibrary& shaders, std::shared_ptr<const EnvironmentMaps> env,
                             const std::string& workDir, int width, int height, int frames)
{
    const std::string heightMap = (std::filesystem::path(workDir) / "bench_height.png").string();
    const std::string flatNormal = (std::filesystem::path(workDir) / "bench_flat_normal.png").string();
    {
        // A flat tangent-space normal map: (0.5, 0.5, 1) encodes +Z.
        std::vector<float> rgb(64 * 64 * 3);
        for (size_t i = 0; i < rgb.size(); i += 3) {
            rgb[i] = 128.0f / 255.0f;
            rgb[i + 1] = 128.0f / 255.0f;
            rgb[i + 2] = 1.0f;
        }
        if (const std::string e = writePng8(flatNormal, 64, 64, rgb.data()); !e.empty())
            throw std::runtime_error(e);
    }
    const std::string whiteMap = (std::filesystem::path(workDir) / "bench_white.png").string();
    {
        const std::vector<float> white(64 * 64 * 3, 1.0f);
        if (const std::string e = writePng8(whiteMap, 64, 64, white.data()); !e.empty())
            throw std::runtime_error(e);
    }
    const auto allLobesOn = [](Material& m) {
        m.clearcoat = 1.0f;
        m.clearcoatRoughness = 0.05f;
        m.sheenColor = glm::vec3(1.0f);
        m.sheenRoughness = 0.4f;
        m.specular = 0.5f;
    };
    struct Case {
        const char* feature;
        BenchScene scene;
        std::function<void(SceneDescription&)> absent, zero;
    };
    const std::vector<Case> cases = {
        {"height_map", BenchScene::PlaneParallax,
         [](SceneDescription& s) { s.material.texture(TextureSlot::Height) = {}; },
         [](SceneDescription& s) { s.material.parallaxScale = 0.0f; }},
        {"normal_map", BenchScene::Sphere, [](SceneDescription&) {},
         [&](SceneDescription& s) {
             s.material.texture(TextureSlot::Normal) = TextureRef{flatNormal, TextureColorSpace::Raw, {}};
             s.material.normalStrength = 0.0f;
         }},
        {"point_light", BenchScene::Sphere, [](SceneDescription& s) { s.light.enabled = false; },
         [](SceneDescription& s) { s.light.intensity = 0.0f; }},
        // Transmission 0 is "absent" by definition (the key drops MATERIAL_TRANSMISSION): both rows
        // show the same key; 1e-3 is the cheapest "present" value.
        {"transmission", BenchScene::Sphere, [](SceneDescription& s) { s.material.transmission = 0.0f; },
         [](SceneDescription& s) { s.material.transmission = 1e-3f; }},
        // Issue 22's shadows (point_shadows and the rest) are timed in pairs: benchShadowFeatures().
        // The layered lobes (docs/lobe-*.md): off at glTF's default (the key is the plain one, so
        // "absent" is also what a material with the lobe at 0 costs), and on at a typical value.
        {"clearcoat", BenchScene::Sphere, [](SceneDescription& s) { s.material.clearcoat = 0.0f; },
         [](SceneDescription& s) {
             s.material.clearcoat = 1.0f;
             s.material.clearcoatRoughness = 0.05f;
         }},
        {"sheen", BenchScene::Sphere, [](SceneDescription& s) { s.material.sheenColor = glm::vec3(0.0f); },
         [](SceneDescription& s) {
             s.material.sheenColor = glm::vec3(1.0f);
             s.material.sheenRoughness = 0.4f;
         }},
        {"specular", BenchScene::Sphere, [](SceneDescription& s) { s.material.specular = 1.0f; },
         [](SceneDescription& s) { s.material.specular = 0.5f; }},
        // Issue 21: the volume under full transmission (thin-walled transmission is "absent", so the row
        // is what the thickness adds), and the sphere blended over the sky (two draws) against opaque.
        {"volume", BenchScene::Sphere,
         [](SceneDescription& s) {
             s.material.transmission = 1.0f;
             s.material.thickness = 0.0f;
         },
         [](SceneDescription& s) {
             s.material.transmission = 1.0f;
             s.material.thickness = 1.0f;
             s.material.attenuationColor = glm::vec3(0.3f, 0.75f, 0.7f);
             s.material.attenuationDistance = 0.6f;
         }},
        {"blend", BenchScene::Sphere, [](SceneDescription& s) { s.material.alphaMode = AlphaMode::Opaque; },
         [](SceneDescription& s) {
             s.material.alphaMode = AlphaMode::Blend;
             s.material.opacity = 0.5f;
         }},
        // The lobes' factor textures (docs/exchange.md): every lobe on, the six slots empty (each reads
        // the 1x1 white) against six 64x64 maps of 1, the same image.
        {"lobe_textures", BenchScene::Sphere, [allLobesOn](SceneDescription& s) { allLobesOn(s.material); },
         [&](SceneDescription& s) {
             allLobesOn(s.material);
             for (TextureSlot slot : {TextureSlot::Clearcoat, TextureSlot::ClearcoatRoughness, TextureSlot::SheenColor,
                                      TextureSlot::SheenRoughness, TextureSlot::Specular, TextureSlot::SpecularColor})
                 s.material.texture(slot).path = whiteMap;
         }},
        {"anisotropy", BenchScene::Sphere, [](SceneDescription& s) { s.material.anisotropy = 0.0f; },
         [](SceneDescription& s) {
             s.material.anisotropy = 0.8f;
             s.material.anisotropyRotation = 0.5f;
         }},
        // The specular lobe by 64 importance-sampled taps (RenderOptions::sampledSpecular, docs/ibl.md)
        // against the split sum's one lookup: a render option, so "zero" is the option on.
        {"sampled_specular", BenchScene::Sphere, [](SceneDescription& s) { s.options.sampledSpecular = false; },
         [](SceneDescription& s) { s.options.sampledSpecular = true; }},
        // The same on a sheen material, whose Charlie lobe then takes 64 taps of its own.
        {"sampled_sheen", BenchScene::Sphere,
         [](SceneDescription& s) {
             s.material.sheenColor = glm::vec3(1.0f);
             s.material.sheenRoughness = 0.5f;
             s.options.sampledSpecular = false;
         },
         [](SceneDescription& s) {
             s.material.sheenColor = glm::vec3(1.0f);
             s.material.sheenRoughness = 0.5f;
             s.options.sampledSpecular = true;
         }},
        // The thin film (docs/lobe-iridescence.md): the same key off, on a metal so the film shows.
        {"iridescence", BenchScene::Sphere, [](SceneDescription& s) { s.material.iridescence = 0.0f; },
         [](SceneDescription& s) {
             s.material.iridescence = 1.0f;
             s.material.iridescenceThickness = glm::vec2(100.0f, 450.0f);
         }},
    };
    nlohmann::json out = nlohmann::json::array();
    for (const Case& c : cases) {
        BenchSceneSetup absent = makeBenchScene(c.scene, heightMap, float(width) / float(height));
        BenchSceneSetup zero = absent;
        c.absent(absent.scene);
        c.zero(zero.scene);
        SceneRenderer renderer(shaders);
        renderer.setEnvironment(env);
        const FrameTiming a = timeFrames(renderer, absent, width, height, frames);
        const FrameTiming z = timeFrames(renderer, zero, width, height, frames);
        const auto errors = renderer.takeTextureErrors();
        if (!errors.empty())
            throw std::runtime_error("bench features: " + errors.front());
        out.push_back({{"feature", c.feature},
                       {"scene", benchSceneName(c.scene)},
                       {"size", sizeName(width, height)},
                       {"absent", toJson(a)},
                       {"presentZeroStrength", toJson(z)},
                       {"ratio", a.wallMs.median > 0.0 ? z.wallMs.median / a.wallMs.median : 0.0}});
    }
    for (auto& row : benchShadowFeatures(shaders, env, width, height, frames))
        out.push_back(std::move(row));
    return out;
}

nlohmann::json benchInvalidation(ShaderLibrary& shaders, std::shared_ptr<const EnvironmentMaps> env,
                                 const std::string& heightMap, int width, int height, int frames)
{
    SceneRenderer renderer(shaders);
    renderer.setEnvironment(env);
    BenchSceneSetup setup = makeBenchScene(BenchScene::PlaneParallax, heightMap, float(width) / float(height));
    const FrameTiming steady = timeFrames(renderer, setup, width, height, frames);
    OffscreenTarget out(width, height);
    OffscreenTarget resized(width / 2 + 1, height / 2 + 1);
    // One changed frame each: its cost against the steady frame, and what it compiled.
    const auto changed = [&](const char* name, const std::function<void()>& edit, const RenderTarget& target) {
        edit();
        const size_t before = shaders.compiledProgramCount();
        const double ms = fencedMs([&] { renderer.render(setup.scene, target); });
        return nlohmann::json{{"change", name},
                              {"frameMs", ms},
                              {"programsCompiled", int(shaders.compiledProgramCount() - before)},
                              // The renderer has no baker: an environment is only ever replaced by
                              // setEnvironment(), so no edit here can re-bake.
                              {"rebakes", 0}};
    };
    nlohmann::json changes = nlohmann::json::array();
    changes.push_back(changed("material_roughness", [&] { setup.scene.material.roughness = 0.8f; }, out.target));
    changes.push_back(changed("material_base_color", [&] { setup.scene.material.baseColor = {0.2f, 0.5f, 0.9f}; }, out.target));
    changes.push_back(changed("environment_rotation", [&] { setup.scene.environment.rotationDegrees = 90.0f; }, out.target));
    changes.push_back(changed("resize", [] {}, resized.target));
    return {{"scene", benchSceneName(BenchScene::PlaneParallax)}, {"steady", toJson(steady)}, {"changes", changes}};
}

nlohmann::json benchStiff(ShaderLibrary& shaders, IblBaker& baker, const std::string& heightMap, int width,
                          int height, int frames)
{
    const HdrImage sky = makeSunSky(1e5f);
    std::shared_ptr<EnvironmentMaps> env;
    std::vector<double> bakeMs;
    for (int i = 0; i < std::max(1, frames); ++i)
        bakeMs.push_back(fencedMs([&] { env = std::make_shared<EnvironmentMaps>(baker.bake(sky, BakeSettings{})); }));
    // Every prefilter mip and the irradiance resampled to lat-long: all finite, and how bright.
    bool bakeFinite = true;
    float bakeMax = 0.0f;
    const auto scan = [&](GLuint cube, int lod) {
        for (const glm::vec3& p : baker.cubeToLatLong(cube, lod, 64, 32).pixels)
            for (int c = 0; c < 3; ++c) {
                if (!std::isfinite(p[c]))
                    bakeFinite = false;
                else
                    bakeMax = std::max(bakeMax, p[c]);
            }
    };
    for (int m = 0; m < env->prefilterLevels; ++m)
        scan(env->prefiltered.id(), m);
    const float prefilterMax = bakeMax;
    bakeMax = 0.0f;
    scan(env->irradiance.id(), 0);
    // Energy check: E(n)/pi toward the sun summed over the source's pixels (solid angle of a
    // lat-long pixel: (2 pi / W) (pi / H) cos(elevation)); the irradiance map's brightest texel
    // must be near it, so no firefly suppression threw the sun's energy away.
    const glm::vec3 sunDir(std::cos(glm::radians(30.0f)), std::sin(glm::radians(30.0f)), 0.0f);
    double reference = 0.0;
    for (int y = 0; y < sky.height; ++y)
        for (int x = 0; x < sky.width; ++x) {
            const double phi = 2.0 * glm::pi<double>() * ((x + 0.5) / sky.width - 0.5);
            const double el = glm::pi<double>() * (0.5 - (y + 0.5) / sky.height);
            const glm::dvec3 d(std::cos(el) * std::cos(phi), std::sin(el), std::cos(el) * std::sin(phi));
            const double cosine = std::max(0.0, glm::dot(d, glm::dvec3(sunDir)));
            const double omega = (2.0 * glm::pi<double>() / sky.width) * (glm::pi<double>() / sky.height) * std::cos(el);
            reference += double(sky.at(x, y).r) * cosine * omega / glm::pi<double>();
        }

    struct Case {
        const char* name;
        BenchScene scene;
        std::function<void(SceneDescription&)> edit;
    };
    const std::vector<Case> cases = {
        {"sun_1e5_roughness_0", BenchScene::Sphere, [](SceneDescription& s) { s.material.roughness = 0.0f; }},
        {"sun_1e5_roughness_1", BenchScene::Sphere, [](SceneDescription& s) { s.material.roughness = 1.0f; }},
        {"sun_1e5_metal_roughness_0", BenchScene::Sphere,
         [](SceneDescription& s) {
             s.material.roughness = 0.0f;
             s.material.metallic = 1.0f;
         }},
        {"grazing_view_plane", BenchScene::PlaneParallax,
         [](SceneDescription& s) {
             s.material.texture(TextureSlot::Height) = {};
             s.camera.pitchDegrees = 1.0f;
         }},
        {"parallax_max_scale_grazing", BenchScene::PlaneParallax,
         [](SceneDescription& s) {
             s.material.parallaxScale = 0.25f; // the schema's maximum
             s.material.parallaxMaxSteps = 256;
             s.camera.pitchDegrees = 5.0f;
         }},
    };
    nlohmann::json rows = nlohmann::json::array();
    for (const Case& c : cases) {
        BenchSceneSetup setup = makeBenchScene(c.scene, heightMap, float(width) / float(height));
        c.edit(setup.scene);
        SceneRenderer renderer(shaders);
        renderer.setEnvironment(env);
        const FrameTiming t = timeFrames(renderer, setup, width, height, frames, true);
        nlohmann::json j = toJson(t);
        j["case"] = c.name;
        j["size"] = sizeName(width, height);
        j["finite"] = t.finite;
        j["maxHdrValue"] = t.maxValue;
        rows.push_back(j);
    }
    return {{"sunRadiance", 1e5},
            {"bakeMs", toJson(summarize(bakeMs))},
            {"bakeFinite", bakeFinite},
            {"prefilterMaxValue", prefilterMax},
            {"irradianceMaxValue", bakeMax},
            {"irradianceReferenceTowardSun", reference},
            {"cases", rows}};
}

} // namespace lookbench::bench
