// The features section's rows for issue 22's shadows: point-light shadows, contact occlusion from the
// preview sphere and from a model, and the shadow catcher. Each row times its scene with the feature
// off and on in two renderers of their own, frame for frame alternately (timePairs), so a load change
// on the shared machine moves both sides of each pair; `ratio` is the median of the pairs' ratios.
// "absent" is the feature off: its key lacks the feature's define (the bench CLI test checks it), so
// no program with it runs and nothing of it is allocated. The model's occlusion map is baked once per
// model and pose: its bake times are reported beside the row (`bakeMs` for the row's 2048-triangle
// model; the 1M-triangle model's first bake with its BVH and a re-bake after a move), steady frames pay
// one tap. `backgroundBake`: the first bake on the renderer's worker while frames are drawn
// (bench_background_bake.cpp).
#include "bench/bench_parts.h"

#include "geometry/primitives.h"
#include "render/ground_occlusion.h"

#include <chrono>
#include <functional>
#include <tuple>
#include <utility>

namespace lookbench::bench {
namespace {

// A 64 x 32 UV sphere of radius 1 at the origin as a model: the preview sphere's place, seen as triangles.
std::shared_ptr<const ModelData> sphereModel()
{
    auto m = std::make_shared<ModelData>();
    ModelPrimitive p;
    p.mesh = makeUvSphere(1.0f, 64, 32);
    p.material = -1;
    m->primitives.push_back(std::move(p));
    ModelInstance inst;
    inst.primitive = 0;
    m->instances.push_back(inst);
    m->boundsMin = glm::vec3(-1.0f);
    m->boundsMax = glm::vec3(1.0f);
    return m;
}

struct ShadowCase {
    const char* feature;
    const char* scene;
    bool model; // the sphere model instead of the preview sphere (the shown key is then the plane's)
    std::function<void(SceneDescription&, bool on)> set;
};

} // namespace

nlohmann::json benchShadowFeatures(ShaderLibrary& shaders, std::shared_ptr<const EnvironmentMaps> env, int width,
                                   int height, int frames)
{
    const auto ground = [](SceneDescription& s) {
        s.objects.showPlane = true;
        s.light.enabled = true;
    };
    const std::vector<ShadowCase> cases = {
        {"point_shadows", "sphere_on_plane", false,
         [&](SceneDescription& s, bool on) {
             ground(s);
             s.light.castsShadows = on;
         }},
        {"contact_occlusion", "sphere_on_plane", false,
         [&](SceneDescription& s, bool on) {
             ground(s);
             s.options.contactOcclusion = on;
         }},
        {"model_occlusion", "model_sphere_on_plane", true,
         [&](SceneDescription& s, bool on) {
             ground(s);
             s.options.contactOcclusion = on;
         }},
        // With the light's shadow and the model's occlusion on both sides: the catcher's own cost.
        {"shadow_catcher", "model_sphere_on_plane", true,
         [&](SceneDescription& s, bool on) {
             ground(s);
             s.light.castsShadows = true;
             s.options.contactOcclusion = true;
             s.objects.shadowCatcher = on;
         }},
    };
    const std::shared_ptr<const ModelData> model = sphereModel();
    nlohmann::json out = nlohmann::json::array();
    for (const ShadowCase& c : cases) {
        SceneDescription off, on;
        for (auto [scene, state] : {std::pair{&off, false}, std::pair{&on, true}}) {
            scene->objects.showSphere = !c.model;
            scene->objects.showModel = c.model;
            scene->material.roughness = 0.35f;
            scene->material.metallic = 0.5f;
            c.set(*scene, state);
        }
        SceneRenderer a(shaders), b(shaders);
        for (SceneRenderer* r : {&a, &b}) {
            r->setEnvironment(env);
            r->setModel(c.model ? model : nullptr);
        }
        const OffscreenTarget target(width, height);
        FrameTiming absent, present;
        absent.firstFrameMs = fencedMs([&] { a.render(off, target.target); });
        present.firstFrameMs = fencedMs([&] { b.render(on, target.target); });
        const PairedTiming t = timePairs([&] { a.render(off, target.target); }, [&] { b.render(on, target.target); },
                                         frames);
        for (auto [timing, renderer, wall] : {std::tuple{&absent, &a, t.firstMs}, std::tuple{&present, &b, t.secondMs}}) {
            const FrameStats& s = renderer->lastFrame();
            timing->wallMs = wall;
            timing->gpuMs = summarize({s.gpuMs});
            timing->drawCalls = s.drawCalls;
            timing->culledDraws = s.culledDraws;
            timing->coveredFraction = s.coveredFraction;
            timing->directDisplay = s.directDisplay;
            timing->displayResolved = s.displayResolved;
            timing->shaderKey = s.shaderKey;
        }
        nlohmann::json row{{"feature", c.feature},
                           {"scene", c.scene},
                           {"size", std::to_string(width) + "x" + std::to_string(height)},
                           {"paired", true},
                           {"absent", toJson(absent)},
                           {"presentZeroStrength", toJson(present)},
                           {"ratio", t.secondOverFirst}};
        if (std::string(c.feature) == "model_occlusion") {
            const auto start = std::chrono::steady_clock::now();
            const render::GroundOcclusionMap map =
                render::bakeGroundOcclusion({model.get(), on.objects.modelTransform, on.objects.planeTransform, {}});
            row["bakeMs"] = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
            row["bakeTexels"] = map.size * map.size;
            row["bakeRaysPerTexel"] = render::GroundOcclusionSettings{}.raysPerTexel;
            // The 1M-triangle model (model_1m) 1 above the plane: its first bake builds the BVH, a new
            // pose only re-casts the rays.
            const BenchSceneSetup big = makeBenchScene(BenchScene::MillionTriangles, "", float(width) / float(height));
            render::GroundOcclusionBaker baker;
            render::GroundOcclusionInputs inputs{big.model.get(), big.scene.objects.modelTransform,
                                                 big.scene.objects.planeTransform, {}};
            const auto timed = [&] {
                const auto t0 = std::chrono::steady_clock::now();
                baker.bake(inputs);
                return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
            };
            row["bakeMillionTrianglesMs"] = timed();
            inputs.modelTransform.position.x += 0.25f;
            row["rebakeMillionTrianglesMs"] = timed();
            row["backgroundBake"] = benchBackgroundBake(shaders, env, big, width, height);
        }
        const auto errors = b.takeTextureErrors();
        if (!errors.empty())
            throw std::runtime_error("bench features: " + errors.front());
        out.push_back(row);
    }
    return out;
}

} // namespace lookbench::bench
