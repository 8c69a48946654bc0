#include "bench/bench_runner.h"

#include "bench/bench_shaders.h"
#include "bench/bench_parts.h"
#include "bench/bench_tutorial.h"
#include "bench/sun_split_accuracy.h"
#include "math/sun_detection.h"

#include <algorithm>
#include <filesystem>
#include <stdexcept>
#include <thread>

namespace lookbench::bench {
namespace {

// Issue 22's sun split in the shaded image (bench/sun_split_accuracy.h): the first of the bench's
// HDRIs that has a sun, and two synthetic sun-and-sky environments. `detailed` (the section run alone,
// --only hdriSun) adds the layered materials and the error's breakdown, which take minutes more.
nlohmann::json benchHdriSun(ShaderLibrary& shaders, const std::vector<std::string>& hdris, int runs,
                            std::pair<int, int> frameSize, int frames, bool detailed)
{
    for (const std::string& path : hdris) {
        std::string error;
        auto image = loadHdri(path, nullptr, &error);
        if (!image)
            throw std::runtime_error(error);
        if (!detectSun(*image).sun.present)
            continue;
        SunSplitSettings settings;
        settings.bakeRuns = runs;
        settings.breakdown = detailed;
        if (detailed)
            for (SunSplitMaterial& m : sunSplitLayeredMaterials())
                settings.materials.push_back(m);
        const std::string name = std::filesystem::path(path).filename().string();
        nlohmann::json frameCost = benchSunFrames(shaders, *image, frameSize.first, frameSize.second, frames);
        nlohmann::json out = toJson(measureSunSplit(shaders, sunSplitEnvironments(name, std::move(*image)), settings));
        out["frames"] = std::move(frameCost);
        return out;
    }
    throw std::runtime_error("bench hdriSun: none of the HDRIs has a sun (try --hdri resources/hdri/sunset.exr)");
}

} // namespace

nlohmann::json runBench(const BenchOptions& o)
{
    if (o.hdris.empty())
        throw std::runtime_error("bench: no HDRI to bake");
    if (o.sizes.empty() || o.frames < 1)
        throw std::runtime_error("bench: needs at least one size and one frame");
    const int runs = o.frames;
    std::string error;
    const auto image = loadHdri(o.hdris.front(), nullptr, &error);
    if (!image)
        throw std::runtime_error(error);
    const std::string heightMap = (std::filesystem::path(o.workDir) / "bench_height.png").string();
    if (const std::string e = writeBenchHeightMap(heightMap, 512); !e.empty())
        throw std::runtime_error(e);

    ShaderLibrary shaders(benchShaderLoader());
    IblBaker baker(shaders);
    nlohmann::json report;
    report["machine"] = {{"glRenderer", o.glRenderer},
                         {"glVersion", o.glVersion},
                         {"hardwareThreads", std::thread::hardware_concurrency()}};
    nlohmann::json sizes = nlohmann::json::array();
    for (const auto& [w, h] : o.sizes)
        sizes.push_back(std::to_string(w) + "x" + std::to_string(h));
    report["settings"] = {{"frames", o.frames}, {"sizes", sizes}, {"hdri", o.hdris.front()}};

    if (!o.only.empty()) {
        // A section on its own (--only): what it needs and nothing else.
        auto env = std::make_shared<EnvironmentMaps>(baker.bake(*image, BakeSettings{}));
        const std::vector<BenchScene> kinds = allBenchScenes();
        std::vector<BenchSceneSetup> scenes;
        const float aspect = float(o.sizes.front().first) / float(o.sizes.front().second);
        for (BenchScene k : kinds)
            scenes.push_back(makeBenchScene(k, heightMap, aspect));
        for (const std::string& section : o.only) {
            if (section == "features") { // issue 22: the shadow rows without the rest of the bench
                report[section] = benchFeatures(shaders, env, o.workDir, o.sizes.front().first,
                                                o.sizes.front().second, o.frames);
                continue;
            }
            if (section == "hdriSun") {
                report[section] = benchHdriSun(shaders, o.hdris, std::min(o.frames, 5), o.sizes.front(), o.frames, true);
                continue;
            }
            if (section != "interactiveLatency")
                throw std::runtime_error("--only " + section +
                                         ": not a section that runs alone (interactiveLatency, features, "
                                         "hdriSun)");
            report[section] = benchInteractiveLatency(shaders, env, scenes, kinds, o.sizes, o.frames);
        }
        return report;
    }
    report["bake"] = benchBake(baker, *image, runs);
    report["brdfLut"] = benchBrdfLut(baker, runs);
    report["hdriSwitch"] = benchHdriSwitch(shaders, baker, o.hdris, runs);

    auto env = std::make_shared<EnvironmentMaps>(baker.bake(*image, BakeSettings{}));
    const std::vector<BenchScene> kinds = allBenchScenes();
    std::vector<BenchSceneSetup> scenes;
    const float aspect = float(o.sizes.front().first) / float(o.sizes.front().second);
    for (BenchScene k : kinds)
        scenes.push_back(makeBenchScene(k, heightMap, aspect));

    report["frames"] = benchFrames(shaders, env, scenes, kinds, o.sizes, o.frames);
    // Issue 7's goal: scene (c) at most 0.7x the tutorial's frame time with the same MSAA, both
    // measured here, frame for frame.
    const auto grid = std::find(kinds.begin(), kinds.end(), BenchScene::SphereGrid) - kinds.begin();
    report["tutorialFrames"] = benchTutorialFrames(shaders, baker, *image, env, scenes[size_t(grid)], o.sizes, o.frames);
    const auto sphere = std::find(kinds.begin(), kinds.end(), BenchScene::Sphere) - kinds.begin();
    report["sphereVsGrid"] =
        benchSphereVsGrid(shaders, env, scenes[size_t(sphere)], scenes[size_t(grid)], o.sizes, o.frames);
    report["displayPaths"] = benchDisplayPaths(shaders, env, scenes, kinds, o.sizes, o.frames);
    report["shaderCompile"] = benchShaderCompile(scenes, env);
    report["gpuMemory"] = gpuMemory(*env, o.sizes, 4, scenes);
    const auto [w0, h0] = o.sizes.front();
    report["features"] = benchFeatures(shaders, env, o.workDir, w0, h0, o.frames);
    report["invalidation"] = benchInvalidation(shaders, env, heightMap, w0, h0, o.frames);
    report["stiff"] = benchStiff(shaders, baker, heightMap, w0, h0, o.frames);
    report["interactiveLatency"] = benchInteractiveLatency(shaders, env, scenes, kinds, o.sizes, o.frames);
    // Measured where one of the HDRIs has a sun; a bench of sunless HDRIs says so instead of failing.
    try {
        report["hdriSun"] = benchHdriSun(shaders, o.hdris, std::min(o.frames, 5), o.sizes.front(), o.frames, false);
    } catch (const std::runtime_error& e) {
        report["hdriSun"] = {{"skipped", e.what()}};
    }
    return report;
}

} // namespace lookbench::bench
