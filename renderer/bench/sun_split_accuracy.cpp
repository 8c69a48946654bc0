#include "bench/sun_split_accuracy.h"

#include "bench/bench_stats.h"
#include "ibl/ibl_baker.h"
#include "math/constants.h"
#include "math/sun_detection.h"
#include "math/sun_sky.h"
#include "math/sun_split.h"
#include "render/reference_renderer.h"
#include "render/scene_renderer.h"

#include <chrono>
#include <cmath>
#include <memory>

namespace lookbench::bench {
namespace {

double luminance(const std::vector<float>& rgb, size_t i)
{
    return 0.2126 * rgb[i * 3] + 0.7152 * rgb[i * 3 + 1] + 0.0722 * rgb[i * 3 + 2];
}

// The preview sphere alone on black (so coverage is luminance > 0), one sample per pixel, the sun
// (if any) 45 degrees to the right of the view and at its own elevation.
SceneDescription sphereScene(float rotationDegrees)
{
    SceneDescription s;
    s.light.enabled = false;
    s.objects.showSphere = true;
    s.objects.showPlane = false;
    s.objects.showModel = false;
    s.options.msaaSamples = 1;
    s.environment.background = BackgroundMode::SolidColor;
    s.environment.backgroundColor = glm::vec3(0.0f);
    s.environment.rotationDegrees = rotationDegrees;
    return s;
}

struct TimedBake {
    std::shared_ptr<EnvironmentMaps> maps;
    double medianMs = 0.0;
};

TimedBake timedBake(IblBaker& baker, const HdrImage& image, const BakeSettings& settings, int runs)
{
    TimedBake out;
    std::vector<double> ms;
    for (int i = 0; i < std::max(runs, 1); ++i) {
        if (out.maps)
            baker.recycle(std::move(*out.maps));
        glFinish();
        const auto start = std::chrono::steady_clock::now();
        out.maps = std::make_shared<EnvironmentMaps>(baker.bake(image, settings));
        glFinish();
        ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    }
    out.medianMs = summarize(ms).median;
    return out;
}

std::vector<float> referenceHalf(ReferenceRenderer& reference, const SceneDescription& scene, int size, int samples)
{
    ReferenceSettings settings;
    settings.samplesPerFrame = 32;
    settings.maxSamplesPerPixel = samples;
    reference.setSettings(settings);
    reference.reset();
    while (reference.wantsMoreFrames(scene, size, size))
        reference.render(scene, RenderTarget{0, size, size});
    return reference.readReferencePixels(nullptr, nullptr);
}

} // namespace

double SunSplitRow::unsplitDenoised() const
{
    return std::sqrt(std::max(unsplit * unsplit - referenceNoise * referenceNoise, 0.0));
}

double SunSplitRow::splitDenoised() const
{
    return std::sqrt(std::max(split * split - referenceNoise * referenceNoise, 0.0));
}

double SunSplitRow::splitSampledDenoised() const
{
    return std::sqrt(std::max(splitSampled * splitSampled - referenceNoise * referenceNoise, 0.0));
}

std::vector<SunSplitEnvironment> sunSplitEnvironments(const std::string& name, HdrImage sunHdri)
{
    std::vector<SunSplitEnvironment> out;
    out.push_back({name, std::move(sunHdri)});
    for (float radius : {0.5f, 3.0f}) {
        SunSky sky;
        sky.sunRadiusDegrees = radius;
        const double e = 35.0 * kPi / 180.0, a = 20.0 * kPi / 180.0;
        sky.sunDirection =
            glm::vec3(float(std::cos(e) * std::cos(a)), float(std::sin(e)), float(std::cos(e) * std::sin(a)));
        char label[64];
        std::snprintf(label, sizeof label, "synthetic sun %.1f deg", double(radius));
        out.push_back({label, makeSunSky(sky, 1024, 512)});
    }
    return out;
}

std::vector<SunSplitMaterial> sunSplitBaseMaterials()
{
    SunSplitMaterial dielectric{"dielectric", Material{}, SunSplitMaterial::RoughnessOf::Base};
    dielectric.material.baseColor = glm::vec3(0.5f);
    SunSplitMaterial metal{"metal", Material{}, SunSplitMaterial::RoughnessOf::Base};
    metal.material.baseColor = glm::vec3(0.95f, 0.64f, 0.54f);
    metal.material.metallic = 1.0f;
    return {dielectric, metal};
}

std::vector<SunSplitMaterial> sunSplitLayeredMaterials()
{
    SunSplitMaterial coat{"clearcoat", Material{}, SunSplitMaterial::RoughnessOf::Clearcoat};
    coat.material.baseColor = glm::vec3(0.5f, 0.1f, 0.05f);
    coat.material.roughness = 0.5f;
    coat.material.clearcoat = 1.0f;
    SunSplitMaterial sheen{"sheen", Material{}, SunSplitMaterial::RoughnessOf::Sheen};
    sheen.material.baseColor = glm::vec3(0.1f, 0.1f, 0.3f);
    sheen.material.roughness = 0.5f;
    sheen.material.sheenColor = glm::vec3(1.0f);
    return {coat, sheen};
}

namespace {

Material withRoughness(const SunSplitMaterial& m, float roughness)
{
    Material out = m.material;
    switch (m.roughnessOf) {
    case SunSplitMaterial::RoughnessOf::Base:
        out.roughness = roughness;
        break;
    case SunSplitMaterial::RoughnessOf::Clearcoat:
        out.clearcoatRoughness = roughness;
        break;
    case SunSplitMaterial::RoughnessOf::Sheen:
        out.sheenRoughness = roughness;
        break;
    }
    return out;
}

// The sphere's pixels (covered, and all 8 neighbours too: no silhouette pixel) and whether each is
// on the rim: N.V < 0.6 on the sphere's disc in the frame (its centroid and area's radius).
struct SphereMask {
    std::vector<size_t> pixels;
    std::vector<bool> rim;
};

SphereMask sphereMask(const std::vector<float>& a, const std::vector<float>& b, int size)
{
    const auto covered = [&](int x, int y) {
        const size_t i = size_t(y) * size_t(size) + size_t(x);
        return luminance(a, i) > 0.0 && luminance(b, i) > 0.0;
    };
    double cx = 0.0, cy = 0.0, area = 0.0;
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x)
            if (covered(x, y)) {
                cx += x;
                cy += y;
                area += 1.0;
            }
    cx /= std::max(area, 1.0);
    cy /= std::max(area, 1.0);
    const double radius = std::sqrt(area / kPi);
    SphereMask mask;
    for (int y = 1; y + 1 < size; ++y)
        for (int x = 1; x + 1 < size; ++x) {
            bool inside = true;
            for (int dy = -1; dy <= 1 && inside; ++dy)
                for (int dx = -1; dx <= 1 && inside; ++dx)
                    inside = covered(x + dx, y + dy);
            if (!inside)
                continue;
            const double rho = std::hypot(x - cx, y - cy) / std::max(radius, 1.0);
            mask.pixels.push_back(size_t(y) * size_t(size) + size_t(x));
            mask.rim.push_back(rho > 0.8); // N.V = sqrt(1 - rho^2) < 0.6
        }
    return mask;
}

// RMS of a per-pixel value over the mask (all, rim only or centre only).
struct RmsSum {
    double sum = 0.0;
    int count = 0;
    void add(double v)
    {
        sum += v * v;
        ++count;
    }
    double rms() const { return std::sqrt(sum / std::max(count, 1)); }
};

} // namespace

SunSplitReport measureSunSplit(ShaderLibrary& shaders, const std::vector<SunSplitEnvironment>& environments,
                               const SunSplitSettings& settings)
{
    SunSplitReport report;
    const int size = settings.size;
    IblBaker baker(shaders);
    for (const SunSplitEnvironment& env : environments) {
        BakeSettings unsplitSettings = settings.bake, splitSettings = settings.bake;
        unsplitSettings.splitSun = false;
        splitSettings.splitSun = true;
        const TimedBake unsplit = timedBake(baker, env.image, unsplitSettings, settings.bakeRuns);
        const TimedBake split = timedBake(baker, env.image, splitSettings, settings.bakeRuns);
        SunSplitEnvironmentReport e;
        e.name = env.name;
        e.sun = split.maps->sunDescription;
        e.found = split.maps->sun.present;
        e.bakeMsUnsplit = unsplit.medianMs;
        e.bakeMsSplit = split.medianMs;
        report.environments.push_back(e);
        // The breakdown's reference of the remaining environment: the HDRI less its sun, baked whole.
        std::shared_ptr<EnvironmentMaps> sunless;
        if (settings.breakdown && e.found)
            sunless = timedBake(baker, removeSun(env.image, detectSun(env.image)), unsplitSettings, 1).maps;
        // The sun 45 degrees right of the view (+z): world azimuth 45 degrees.
        float rotation = 0.0f;
        if (e.found) {
            const glm::vec3 d = split.maps->sun.direction;
            rotation = float(std::atan2(double(d.z), double(d.x)) * 180.0 / kPi) - 45.0f;
        }
        SceneRenderer renderer(shaders);
        ReferenceRenderer reference(shaders, renderer);
        for (const SunSplitMaterial& material : settings.materials)
            for (const float roughness : settings.roughnesses) {
                SceneDescription scene = sphereScene(rotation);
                scene.material = withRoughness(material, roughness);
                renderer.setEnvironment(unsplit.maps);
                const std::vector<float> a = referenceHalf(reference, scene, size, settings.referenceSamples / 2);
                const std::vector<float> b = referenceHalf(reference, scene, size, settings.referenceSamples / 2);
                renderer.renderHdrOnly(scene, size, size, false);
                const std::vector<float> realtimeUnsplit = renderer.readHdrPixels(nullptr, nullptr);
                renderer.setEnvironment(split.maps);
                renderer.renderHdrOnly(scene, size, size, false);
                const std::vector<float> realtimeSplit = renderer.readHdrPixels(nullptr, nullptr);
                SceneDescription sampledScene = scene;
                sampledScene.options.sampledSpecular = true;
                renderer.renderHdrOnly(sampledScene, size, size, false);
                const std::vector<float> realtimeSplitSampled = renderer.readHdrPixels(nullptr, nullptr);
                std::vector<float> restA, restB, realtimeRest;
                if (sunless) {
                    split.maps->sun.present = false; // the split's maps without their sun light
                    renderer.renderHdrOnly(scene, size, size, false);
                    realtimeRest = renderer.readHdrPixels(nullptr, nullptr);
                    split.maps->sun.present = true;
                    renderer.setEnvironment(sunless);
                    restA = referenceHalf(reference, scene, size, settings.referenceSamples / 2);
                    restB = referenceHalf(reference, scene, size, settings.referenceSamples / 2);
                }
                SunSplitRow row;
                row.environment = env.name;
                row.material = material.name;
                row.roughness = roughness;
                row.hasBreakdown = bool(sunless);
                const SphereMask mask = sphereMask(a, b, size);
                RmsSum unsplitSum, splitSum, sampledSum, noiseSum, vsSum, restSum, sunSum, rimSum, centreSum,
                    restNoiseSum;
                for (size_t k = 0; k < mask.pixels.size(); ++k) {
                    const size_t i = mask.pixels[k];
                    const double la = luminance(a, i), lb = luminance(b, i), ref = 0.5 * (la + lb);
                    const double splitValue = luminance(realtimeSplit, i), unsplitValue = luminance(realtimeUnsplit, i);
                    unsplitSum.add((unsplitValue - ref) / ref);
                    splitSum.add((splitValue - ref) / ref);
                    sampledSum.add((luminance(realtimeSplitSampled, i) - ref) / ref);
                    // The mean of two independent halves: its noise is half their difference.
                    noiseSum.add(0.5 * (la - lb) / ref);
                    vsSum.add((splitValue - unsplitValue) / std::max(unsplitValue, 1e-6));
                    (mask.rim[k] ? rimSum : centreSum).add((splitValue - ref) / ref);
                    if (sunless) {
                        const double ra = luminance(restA, i), rb = luminance(restB, i), restRef = 0.5 * (ra + rb);
                        const double rest = luminance(realtimeRest, i);
                        restSum.add((rest - restRef) / ref);
                        sunSum.add(((splitValue - rest) - (ref - restRef)) / ref);
                        restNoiseSum.add(0.5 * (ra - rb) / ref);
                    }
                }
                row.pixels = int(mask.pixels.size());
                row.unsplit = unsplitSum.rms();
                row.split = splitSum.rms();
                row.splitSampled = sampledSum.rms();
                row.referenceNoise = noiseSum.rms();
                row.splitVsUnsplit = vsSum.rms();
                row.breakdown.rim = rimSum.rms();
                row.breakdown.centre = centreSum.rms();
                row.breakdown.rimPixels = rimSum.count;
                row.breakdown.centrePixels = centreSum.count;
                row.breakdown.remaining = restSum.rms();
                row.breakdown.sun = sunSum.rms();
                row.breakdown.remainingNoise = restNoiseSum.rms();
                report.rows.push_back(row);
            }
        if (sunless)
            baker.recycle(std::move(*sunless));
        baker.recycle(std::move(*split.maps));
    }
    return report;
}

nlohmann::json toJson(const SunSplitReport& report)
{
    nlohmann::json envs = nlohmann::json::array(), rows = nlohmann::json::array();
    for (const SunSplitEnvironmentReport& e : report.environments)
        envs.push_back({{"environment", e.name},
                        {"sun", e.sun},
                        {"found", e.found},
                        {"bakeMsUnsplit", e.bakeMsUnsplit},
                        {"bakeMsSplit", e.bakeMsSplit},
                        {"splitOverUnsplit", e.bakeMsUnsplit > 0.0 ? e.bakeMsSplit / e.bakeMsUnsplit : 0.0}});
    for (const SunSplitRow& r : report.rows) {
        rows.push_back({{"environment", r.environment},
                        {"material", r.material},
                        {"roughness", r.roughness},
                        {"rmsRelativeUnsplit", r.unsplit},
                        {"rmsRelativeSplit", r.split},
                        {"referenceNoise", r.referenceNoise},
                        {"rmsRelativeUnsplitDenoised", r.unsplitDenoised()},
                        {"rmsRelativeSplitDenoised", r.splitDenoised()},
                        {"rmsRelativeSplitSampledDenoised", r.splitSampledDenoised()},
                        {"splitVsUnsplit", r.splitVsUnsplit},
                        {"rmsRelativeRim", r.breakdown.rim},
                        {"rmsRelativeCentre", r.breakdown.centre},
                        {"pixels", r.pixels}});
        if (r.hasBreakdown)
            rows.back()["breakdown"] = {{"remainingEnvironment", r.breakdown.remaining},
                                        {"remainingEnvironmentReferenceNoise", r.breakdown.remainingNoise},
                                        {"sun", r.breakdown.sun}};
    }
    return {{"environments", envs}, {"rows", rows}};
}

} // namespace lookbench::bench
