// Issue 22's split sun, frame cost: the sphere on the ground under the HDRI's maps baked whole (no
// sun bit) against the same HDRI split (SunLight, with and without SunShadows), frame for frame in
// renderers of their own (timePairs). The two sides' maps differ only in what the sun adds.
#include "bench/bench_parts.h"

namespace lookbench::bench {

nlohmann::json benchSunFrames(ShaderLibrary& shaders, const HdrImage& image, int width, int height, int frames)
{
    IblBaker baker(shaders);
    BakeSettings whole, split;
    split.splitSun = true;
    auto wholeMaps = std::make_shared<EnvironmentMaps>(baker.bake(image, whole));
    auto splitMaps = std::make_shared<EnvironmentMaps>(baker.bake(image, split));
    if (!splitMaps->sun.present)
        return {{"skipped", "the HDRI's sun was not split off"}};

    SceneDescription base;
    base.objects.showSphere = true;
    base.objects.showPlane = true;
    base.light.enabled = false;
    base.material.roughness = 0.35f;
    base.material.metallic = 0.5f;
    base.environment.splitSun = true;

    nlohmann::json rows = nlohmann::json::array();
    for (const bool shadows : {false, true}) {
        SceneDescription off = base, on = base;
        on.environment.sunShadows = shadows;
        SceneRenderer a(shaders), b(shaders);
        a.setEnvironment(wholeMaps);
        b.setEnvironment(splitMaps);
        const OffscreenTarget target(width, height);
        const double firstOff = fencedMs([&] { a.render(off, target.target); });
        const double firstOn = fencedMs([&] { b.render(on, target.target); });
        const PairedTiming t = timePairs([&] { a.render(off, target.target); }, [&] { b.render(on, target.target); },
                                         frames);
        for (SceneRenderer* r : {&a, &b}) {
            const auto errors = r->takeTextureErrors();
            if (!errors.empty())
                throw std::runtime_error("bench sun frames: " + errors.front());
        }
        rows.push_back({{"feature", shadows ? "sun_light_and_shadows" : "sun_light"},
                        {"scene", "sphere_on_plane"},
                        {"size", std::to_string(width) + "x" + std::to_string(height)},
                        {"paired", true},
                        {"absentKey", a.lastFrame().shaderKey},
                        {"presentKey", b.lastFrame().shaderKey},
                        {"absentMs", toJson(t.firstMs)},
                        {"presentMs", toJson(t.secondMs)},
                        {"absentFirstFrameMs", firstOff},
                        {"presentFirstFrameMs", firstOn},
                        {"ratio", t.secondOverFirst}});
    }
    return rows;
}

} // namespace lookbench::bench
