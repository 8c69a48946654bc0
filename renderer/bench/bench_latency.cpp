// Section interactiveLatency: input to pixels while dragging, at each bench size, before and after
// the interactive resolution (render/interactive_resolution.h). "Before" is the full frame the
// viewport drew for every input; "after" is the frame it draws now while input continues, at the
// scale its policy picks from the measured full frame. Each reduced frame right after a full one,
// so a load change on the shared machine moves both sides of a pair; the ratio is their median.
#include "bench/bench_parts.h"

#include "render/interactive_resolution.h"

#include <cmath>

namespace lookbench::bench {
namespace {
// One step of an orbit drag: two degrees of yaw, as a few pixels of mouse movement give.
void orbitInput(SceneDescription& scene)
{
    scene.camera.yawDegrees = std::fmod(scene.camera.yawDegrees + 2.0f, 360.0f);
}
} // namespace

nlohmann::json benchInteractiveLatency(ShaderLibrary& shaders, std::shared_ptr<const EnvironmentMaps> env,
                                       const std::vector<BenchSceneSetup>& scenes,
                                       const std::vector<BenchScene>& kinds,
                                       const std::vector<std::pair<int, int>>& sizes, int frames)
{
    nlohmann::json out = nlohmann::json::array();
    for (size_t i = 0; i < scenes.size(); ++i) {
        if (kinds[i] != BenchScene::Sphere && kinds[i] != BenchScene::SphereGrid)
            continue; // the editor's own scene, and the heavy one
        SceneRenderer renderer(shaders);
        renderer.setEnvironment(env);
        renderer.setModel(scenes[i].model);
        SceneDescription scene = scenes[i].scene;
        for (const auto& [w, h] : sizes) {
            OffscreenTarget target(w, h);
            // Every input moves the camera, as an orbit drag does.
            const auto input = [&] { orbitInput(scene); };
            render::InteractiveResolution policy;
            fencedMs([&] { renderer.render(scene, target.target); }); // compiles, allocates the targets
            policy.recordFullFrame(fencedMs([&] { renderer.render(scene, target.target); }));
            const double scale = policy.scaleFor(true);
            const PairedTiming t = timePairs(
                [&] {
                    input();
                    renderer.render(scene, target.target);
                },
                [&] {
                    input();
                    if (scale < 1.0)
                        render::renderReducedFrame(renderer, scene, target.target, scale, nullptr, nullptr);
                    else
                        renderer.render(scene, target.target);
                },
                frames);
            out.push_back({{"scene", benchSceneName(kinds[i])},
                           {"size", std::to_string(w) + "x" + std::to_string(h)},
                           {"msaa", scene.options.msaaSamples},
                           {"budgetMs", policy.budgetMs()},
                           {"reducedScale", scale},
                           {"fullFrameMs", toJson(t.firstMs)},
                           {"interactiveFrameMs", toJson(t.secondMs)},
                           {"interactiveOverFull", t.secondOverFirst}});
        }
    }
    return out;
}

} // namespace lookbench::bench
