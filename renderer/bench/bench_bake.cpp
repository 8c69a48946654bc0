// The bake sections of `lookbench bench`: per-pass bake time, the LUT, and an HDRI switch.
#include "bench/bench_parts.h"

#include "ibl/brdf_lut.h"

#include <chrono>
#include <map>

namespace lookbench::bench {

OffscreenTarget::OffscreenTarget(int width, int height)
    : colour(gl::createTexture(GL_TEXTURE_2D)), fbo(gl::createFramebuffer())
{
    glTextureStorage2D(colour.id(), 1, GL_RGBA8, width, height);
    glNamedFramebufferTexture(fbo.id(), GL_COLOR_ATTACHMENT0, colour.id(), 0);
    target = RenderTarget{fbo.id(), width, height};
}

double fencedMs(const std::function<void()>& work)
{
    glFinish();
    const auto start = std::chrono::steady_clock::now();
    work();
    glFinish();
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

nlohmann::json benchBake(IblBaker& baker, const HdrImage& image, int runs)
{
    const BakeSettings settings;
    // Pass name -> its time in every run, in first-seen order for the report.
    std::vector<std::string> order;
    std::map<std::string, std::vector<double>> passMs;
    std::vector<double> totals, prefilterTotals, freshTotals;
    // Textures the baker allocates anew each time (nothing recycled): what a caller that drops its
    // old maps without IblBaker::recycle() pays.
    for (int run = 0; run < runs; ++run)
        freshTotals.push_back(fencedMs([&] { baker.bake(image, settings); }));
    // One unmeasured bake first: program compilation and first-touch allocations are not per-HDRI costs.
    baker.recycle(baker.bake(image, settings));
    for (int run = 0; run < runs; ++run) {
        std::vector<PassReport> reports;
        double prefilter = 0.0;
        EnvironmentMaps maps;
        const double wall = fencedMs([&] { maps = baker.bake(image, settings, &reports); });
        // The editor's steady state: the maps a new bake replaces go back to the baker.
        baker.recycle(std::move(maps));
        for (const PassReport& r : reports) {
            if (!passMs.count(r.name))
                order.push_back(r.name);
            passMs[r.name].push_back(r.gpuMs);
            if (r.name.rfind("prefilter_", 0) == 0)
                prefilter += r.gpuMs;
        }
        totals.push_back(wall);
        prefilterTotals.push_back(prefilter);
    }
    nlohmann::json passes = nlohmann::json::array();
    for (const std::string& name : order)
        passes.push_back({{"name", name}, {"ms", toJson(summarize(passMs[name]))}});
    return {{"settings",
             {{"cubeSize", settings.cubeSize},
              {"prefilterSize", settings.prefilterSize},
              {"prefilterLevels", settings.resolvedPrefilterLevels()},
              {"prefilterSamples", settings.prefilterSamples},
              {"irradianceSize", settings.irradianceSize},
              {"irradianceMethod", settings.irradianceMethod == IrradianceMethod::SphericalHarmonics ? "sh9" : "convolution"}}},
            {"source", std::to_string(image.width) + "x" + std::to_string(image.height)},
            {"passes", passes},
            {"prefilterMs", toJson(summarize(prefilterTotals))},
            // Upload to last pass finished, one glFinish before and after the whole bake.
            {"totalMs", toJson(summarize(totals))},
            {"totalMsFreshTextures", toJson(summarize(freshTotals))}};
}

nlohmann::json benchBrdfLut(IblBaker& baker, int runs)
{
    int size = 0;
    BrdfLut::table(&size);
    std::vector<double> uploadMs, gpuMs;
    for (int run = 0; run < runs; ++run) {
        uploadMs.push_back(fencedMs([] { BrdfLut lut; }));
        double ms = 0.0;
        baker.computeBrdfLutOnGpu(size, 1024, &ms);
        gpuMs.push_back(ms);
    }
    return {{"size", size},
            // The table is computed at build time and embedded: per HDRI it costs nothing, per
            // renderer one upload.
            {"perHdriMs", 0.0},
            {"uploadMs", toJson(summarize(uploadMs))},
            {"gpuComputeMs1024Samples", toJson(summarize(gpuMs))}};
}

nlohmann::json benchHdriSwitch(ShaderLibrary& shaders, IblBaker& baker, const std::vector<std::string>& hdris,
                               int runs)
{
    SceneRenderer renderer(shaders);
    const BenchSceneSetup setup = makeBenchScene(BenchScene::Sphere, {}, 16.0f / 9.0f);
    OffscreenTarget out(1280, 720);
    // Warm: programs compiled, targets allocated; what remains is what a new HDRI costs.
    renderer.render(setup.scene, out.target);
    std::vector<double> loadMs, bakeMs, frameMs, totalMs;
    std::shared_ptr<EnvironmentMaps> previous;
    for (int run = 0; run < runs; ++run) {
        const std::string& path = hdris[size_t(run) % hdris.size()];
        std::optional<HdrImage> image;
        std::shared_ptr<EnvironmentMaps> maps;
        const auto start = std::chrono::steady_clock::now();
        std::string error;
        loadMs.push_back(fencedMs([&] { image = loadHdri(path, nullptr, &error); }));
        if (!image)
            throw std::runtime_error(error);
        bakeMs.push_back(fencedMs([&] { maps = std::make_shared<EnvironmentMaps>(baker.bake(*image, BakeSettings{})); }));
        frameMs.push_back(fencedMs([&] {
            renderer.setEnvironment(maps);
            renderer.render(setup.scene, out.target);
        }));
        // The replaced environment goes back to the baker for the next switch.
        if (previous && previous.use_count() == 1)
            baker.recycle(std::move(*previous));
        previous = maps;
        totalMs.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    }
    nlohmann::json names = nlohmann::json::array();
    for (const auto& h : hdris)
        names.push_back(h);
    return {{"hdris", names},
            {"size", "1280x720"},
            {"loadMs", toJson(summarize(loadMs))},
            {"bakeMs", toJson(summarize(bakeMs))},
            {"firstFrameMs", toJson(summarize(frameMs))},
            {"totalMs", toJson(summarize(totalMs))}};
}

} // namespace lookbench::bench
