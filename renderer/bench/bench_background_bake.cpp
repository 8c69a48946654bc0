// The model_occlusion row's background bake (issue 22, bake thread): the 1M-triangle model's first
// ground occlusion bake on the renderer's worker while frames of the same scene are drawn back to back
// (the editor orbiting during the bake), against the same frames once the bake is done. Frames during
// the bake draw the empty stand-in map, the same programs as after it: the difference is the worker
// taking cores from the frames (and the frames from the worker: its time is reported as measured here).
#include "bench/bench_parts.h"

#include <chrono>

namespace lookbench::bench {

nlohmann::json benchBackgroundBake(ShaderLibrary& shaders, std::shared_ptr<const EnvironmentMaps> env,
                                   const BenchSceneSetup& big, int width, int height)
{
    SceneDescription scene = big.scene;
    scene.objects.showPlane = true;
    scene.options.contactOcclusion = true;
    SceneRenderer renderer(shaders);
    renderer.setEnvironment(std::move(env));
    renderer.setModel(big.model);
    renderer.setBackgroundWork(true);
    const OffscreenTarget target(width, height);
    std::vector<double> during, after;
    const auto start = std::chrono::steady_clock::now();
    const double firstMs = fencedMs([&] { renderer.render(scene, target.target); }); // asks for the bake
    constexpr int kMostFrames = 400; // a cap, should the bake never end
    while (renderer.backgroundWorkStatus().running && int(during.size()) < kMostFrames)
        during.push_back(fencedMs([&] { renderer.render(scene, target.target); }));
    const double untilDoneMs =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    const BackgroundWorkStatus done = renderer.backgroundWorkStatus();
    const double uploadMs = fencedMs([&] { renderer.render(scene, target.target); }); // takes the map
    const int idleFrames = std::max(5, std::min(int(during.size()), 20));
    for (int i = 0; i < idleFrames; ++i)
        after.push_back(fencedMs([&] { renderer.render(scene, target.target); }));
    return {{"workerBakeMs", done.lastGroundOcclusionMs},
            {"untilDoneMs", untilDoneMs},
            {"firstFrameMs", firstMs},
            {"framesDuringBake", during.size()},
            {"frameMsDuringBake", toJson(summarize(during))},
            {"uploadFrameMs", uploadMs},
            {"frameMsAfterBake", toJson(summarize(after))},
            {"mapUploaded", renderer.backgroundWorkStatus().groundOcclusionUploads == 1}};
}

} // namespace lookbench::bench
