// `lookbench bench` as a user runs it, on a tiny frame: the JSON has every section, every number in
// it is finite, the scenes and cases are all there, and edits compile nothing. Timings are never
// asserted (they belong to the benchmark, and this machine is shared).
#include "support/test_support.h"

#include <nlohmann/json.hpp>

#include <QTest>

#include <cmath>
#include <set>

using lookbench::test::readFileBytes;
using lookbench::test::runLookbench;
using nlohmann::json;

namespace {

// Every number anywhere in `j` is finite; returns the path of the first that is not.
std::string firstNonFinite(const json& j, const std::string& path = "")
{
    if (j.is_number_float() && !std::isfinite(j.get<double>()))
        return path;
    if (j.is_object())
        for (auto it = j.begin(); it != j.end(); ++it)
            if (auto p = firstNonFinite(it.value(), path + "." + it.key()); !p.empty())
                return p;
    if (j.is_array())
        for (size_t i = 0; i < j.size(); ++i)
            if (auto p = firstNonFinite(j[i], path + "[" + std::to_string(i) + "]"); !p.empty())
                return p;
    return {};
}

void checkStats(const json& s, const char* what)
{
    QVERIFY2(s.contains("median") && s.contains("min") && s.contains("max") && s.contains("runs"), what);
    QVERIFY2(s["min"].get<double>() <= s["median"].get<double>(), what);
    QVERIFY2(s["median"].get<double>() <= s["max"].get<double>(), what);
    QVERIFY2(s["min"].get<double>() >= 0.0, what);
}

// A paired section's ratio is the median of the pairs' ratios (num / den), so it lies between the
// smallest and largest ratio the two sides' extremes allow.
void checkPairedRatio(double ratio, const json& num, const json& den)
{
    QVERIFY2(ratio >= num["min"].get<double>() / den["max"].get<double>() &&
                 ratio <= num["max"].get<double>() / den["min"].get<double>(),
             std::to_string(ratio).c_str());
}

} // namespace

class BenchCliTest : public QObject {
    Q_OBJECT
private slots:
    void smallRunHasEverySectionWithFiniteNumbers()
    {
        lookbench::test::TempDir dir;
        const std::string out = dir.file("bench.json");
        const auto r = runLookbench({"bench", "--frames", "2", "--size", "64x64", "--json", QString::fromStdString(out)},
                                    900000);
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        const std::string text = readFileBytes(out);
        QVERIFY(!text.empty());
        const json j = json::parse(text);
        for (const char* section : {"machine", "settings", "bake", "brdfLut", "hdriSwitch", "frames", "shaderCompile",
                                    "gpuMemory", "features", "invalidation", "stiff", "sphereVsGrid", "tutorialFrames",
                                    "displayPaths"})
            QVERIFY2(j.contains(section), section);
        const std::string bad = firstNonFinite(j);
        QVERIFY2(bad.empty(), bad.c_str());
        QCOMPARE(j["settings"]["frames"].get<int>(), 2);

        // Bake: the environment, irradiance and one pass per prefilter mip (6 at the defaults).
        std::set<std::string> passes;
        for (const auto& p : j["bake"]["passes"]) {
            passes.insert(p["name"].get<std::string>());
            checkStats(p["ms"], p["name"].get<std::string>().c_str());
            QCOMPARE(p["ms"]["runs"].get<int>(), 2);
        }
        for (const char* p : {"environment", "irradiance", "prefilter_0", "prefilter_5"})
            QVERIFY2(passes.count(p), p);
        checkStats(j["bake"]["totalMs"], "bake total");
        QVERIFY(j["bake"]["totalMs"]["median"].get<double>() > 0.0);
        QCOMPARE(j["brdfLut"]["perHdriMs"].get<double>(), 0.0);
        checkStats(j["hdriSwitch"]["totalMs"], "switch");
        QCOMPARE(j["hdriSwitch"]["hdris"].size(), size_t(3));

        // Frames: 4 scenes x 1 size x {1, 4} samples.
        QCOMPARE(j["frames"].size(), size_t(8));
        std::set<std::string> scenes;
        for (const auto& f : j["frames"]) {
            scenes.insert(f["scene"].get<std::string>());
            QCOMPARE(f["size"].get<std::string>(), std::string("64x64"));
            checkStats(f["wallMs"], "frame wall");
            checkStats(f["gpuMs"], "frame gpu");
            QCOMPARE(f["wallMs"]["runs"].get<int>(), 2);
            // The bench's target is RGBA8 and its scenes opaque: 1-sample frames skip the HDR target,
            // 4-sample frames are resolved by the display pass.
            QCOMPARE(f["directDisplay"].get<bool>(), f["msaa"].get<int>() == 1);
            QCOMPARE(f["displayResolved"].get<bool>(), f["msaa"].get<int>() == 4);
            if (f["scene"] == "grid_7x7") {
                // The 3 x 3 spheres in view + skybox + the first light's gizmo, lit by the point-light
                // loop; the other 40 spheres lie wholly outside the frustum and are not drawn.
                QCOMPARE(f["drawCalls"].get<int>(), 11);
                QCOMPARE(f["culledDraws"].get<int>(), 40);
                QCOMPARE(f["coveredFraction"].get<double>(), 1.0); // spheres across the whole view
                QVERIFY(f["shaderKey"].get<std::string>().find("USE_PUNCTUAL_LIGHT") != std::string::npos);
            }
            if (f["scene"] == "plane_parallax")
                QVERIFY(f["shaderKey"].get<std::string>().find("HAS_HEIGHT_MAP") != std::string::npos);
            if (f["scene"] == "sphere") {
                QVERIFY(f["shaderKey"].get<std::string>().find("HAS_HEIGHT_MAP") == std::string::npos);
                // Sky around the preview sphere, whose samples are neither cleared nor resolved: 12 %
                // of this square frame (54 % of a 1920x1080 one).
                const double covered = f["coveredFraction"].get<double>();
                QVERIFY2(covered > 0.5 && covered < 0.95, std::to_string(covered).c_str());
            }
        }
        QCOMPARE(scenes, (std::set<std::string>{"sphere", "plane_parallax", "grid_7x7", "model_1m"}));

        // Scene (a) against (c), frame for frame.
        QCOMPARE(j["sphereVsGrid"].size(), size_t(2));
        for (const auto& p : j["sphereVsGrid"]) {
            checkStats(p["sphereWallMs"], "paired sphere frame wall");
            checkStats(p["gridWallMs"], "paired grid frame wall");
            checkPairedRatio(p["gridOverSphere"].get<double>(), p["gridWallMs"], p["sphereWallMs"]);
        }

        // The display shortcuts against the resolved-HDR path, frame for frame, sphere and grid at 1 and 4
        // samples: direct display at 1, the MSAA resolve writing the displayed picture at 4.
        QCOMPARE(j["displayPaths"].size(), size_t(4));
        for (const auto& p : j["displayPaths"]) {
            QCOMPARE(p["shortcut"].get<std::string>(),
                     std::string(p["msaa"].get<int>() == 1 ? "direct display" : "resolve displays"));
            checkStats(p["hdrPathWallMs"], "HDR path frame wall");
            checkStats(p["shortcutWallMs"], "shortcut frame wall");
            checkPairedRatio(p["shortcutOverHdrPath"].get<double>(), p["shortcutWallMs"], p["hdrPathWallMs"]);
        }

        // The tutorial's frame of the grid, rebuilt and timed frame for frame against our grid.
        QCOMPARE(j["tutorialFrames"].size(), size_t(2));
        for (const auto& t : j["tutorialFrames"]) {
            QCOMPARE(t["size"].get<std::string>(), std::string("64x64"));
            checkStats(t["wallMs"], "tutorial frame wall");
            checkStats(t["grid7x7WallMs"], "paired grid frame wall");
            QCOMPARE(t["wallMs"]["runs"].get<int>(), 2);
            checkPairedRatio(t["grid7x7OverTutorial"].get<double>(), t["grid7x7WallMs"], t["wallMs"]);
        }

        QCOMPARE(j["shaderCompile"]["permutations"].size(), size_t(4));
        for (const auto& p : j["shaderCompile"]["permutations"])
            QVERIFY(p["programsCompiled"].get<int>() >= 1); // a fresh library compiles at least the PBR program

        // Memory: the default bake's environment cube is 256^2 x 6 RGBA32F (a 1e5 sun needs float32)
        // with a full mip chain, 4/3 of the base level within 1 % (the chain ends at 1x1).
        const double cubeBytes = 256.0 * 256 * 6 * 16 * 4.0 / 3.0;
        QVERIFY(std::abs(j["gpuMemory"]["environmentBytes"].get<double>() - cubeBytes) < 0.01 * cubeBytes);
        QVERIFY(j["gpuMemory"]["largestSceneTotalBytes"].get<double>() > j["gpuMemory"]["iblTotalBytes"].get<double>());

        // Features: absent leaves the define out; zero strength keeps the map (and its cost) in.
        std::set<std::string> features;
        for (const auto& f : j["features"]) {
            const std::string name = f["feature"].get<std::string>();
            features.insert(name);
            const std::string absent = f["absent"]["shaderKey"].get<std::string>();
            const std::string zero = f["presentZeroStrength"]["shaderKey"].get<std::string>();
            if (name == "height_map") {
                QVERIFY(absent.find("HAS_HEIGHT_MAP") == std::string::npos);
                QVERIFY(zero.find("HAS_HEIGHT_MAP") != std::string::npos);
            }
            if (name == "normal_map") {
                QVERIFY(absent.find("HAS_NORMAL_MAP") == std::string::npos);
                QVERIFY(zero.find("HAS_NORMAL_MAP") != std::string::npos);
            }
            if (name == "point_light") {
                QVERIFY(absent.find("USE_PUNCTUAL_LIGHT") == std::string::npos);
                QVERIFY(zero.find("USE_PUNCTUAL_LIGHT") != std::string::npos);
            }
            if (name == "point_shadows") { // issue 22
                QVERIFY(absent.find("USE_POINT_SHADOWS") == std::string::npos);
                QVERIFY(zero.find("USE_POINT_SHADOWS") != std::string::npos);
            }
            // Issue 22's other shadow rows: off lacks the define, on has it, timed in pairs.
            for (const auto& [feature, define] :
                 {std::pair<std::string, std::string>{"contact_occlusion", "USE_CONTACT_OCCLUSION"},
                  {"model_occlusion", "USE_MODEL_OCCLUSION"}, {"shadow_catcher", "USE_SHADOW_CATCHER"}})
                if (name == feature) {
                    QVERIFY(absent.find(define) == std::string::npos);
                    QVERIFY(zero.find(define) != std::string::npos);
                    QVERIFY(f["paired"].get<bool>());
                }
            if (name == "model_occlusion")
                QVERIFY(f["bakeMs"].get<double>() > 0.0);
            // The layered lobes: off leaves the key as it was, on adds exactly the lobe's bit.
            for (const auto& [lobe, define] : {std::pair<std::string, std::string>{"clearcoat", "MATERIAL_CLEARCOAT"},
                                               {"sheen", "MATERIAL_SHEEN"}, {"specular", "MATERIAL_SPECULAR"},
                                               {"anisotropy", "MATERIAL_ANISOTROPY"},
                                               {"iridescence", "MATERIAL_IRIDESCENCE"}})
                if (name == lobe) {
                    QVERIFY(absent.find("MATERIAL_") == std::string::npos);
                    QCOMPARE(zero.find(define) != std::string::npos, true);
                }
            // Issue 21: the volume adds its bit to transmission; blending adds ALPHA_BLEND.
            if (name == "volume") {
                QVERIFY(absent.find("MATERIAL_TRANSMISSION") != std::string::npos);
                QVERIFY(absent.find("MATERIAL_VOLUME") == std::string::npos);
                QVERIFY(zero.find("MATERIAL_VOLUME") != std::string::npos);
            }
            if (name == "sampled_specular" || name == "sampled_sheen") { // the frame's variant bit added
                QVERIFY(absent.find("SAMPLED_SPECULAR_IBL") == std::string::npos);
                QVERIFY(zero.find("SAMPLED_SPECULAR_IBL") != std::string::npos);
            }
            if (name == "blend") {
                QVERIFY(absent.find("ALPHA_BLEND") == std::string::npos);
                QVERIFY(zero.find("ALPHA_BLEND") != std::string::npos);
            }
        }
        QCOMPARE(features, (std::set<std::string>{"height_map", "normal_map", "point_light", "transmission",
                                                  "point_shadows", "clearcoat", "sheen", "specular", "volume",
                                                  "blend", "lobe_textures", "anisotropy", "contact_occlusion",
                                                  "model_occlusion", "shadow_catcher", "iridescence",
                                                  "sampled_specular", "sampled_sheen"}));

        // Edits: a material slider, a colour or the environment rotation compile nothing.
        QCOMPARE(j["invalidation"]["changes"].size(), size_t(4));
        for (const auto& c : j["invalidation"]["changes"]) {
            QCOMPARE(c["programsCompiled"].get<int>(), 0);
            QCOMPARE(c["rebakes"].get<int>(), 0);
        }

        // Stiff cases: a 1e5 sun bakes to finite maps, its energy reaches the irradiance map (within
        // 15 %: SH9's truncation of the clamped cosine for a near-point source is ~10 % at the peak,
        // and the 64 x 32 read-back misses the exact sun direction), every case renders finite pixels.
        QVERIFY(j["stiff"]["bakeFinite"].get<bool>());
        const double irradiance = j["stiff"]["irradianceMaxValue"].get<double>();
        const double reference = j["stiff"]["irradianceReferenceTowardSun"].get<double>();
        QVERIFY2(std::abs(irradiance / reference - 1.0) < 0.15, qPrintable(QString::number(irradiance / reference)));
        QVERIFY(j["stiff"]["prefilterMaxValue"].get<double>() > 1.0);
        QCOMPARE(j["stiff"]["cases"].size(), size_t(5));
        for (const auto& c : j["stiff"]["cases"])
            QVERIFY2(c["finite"].get<bool>(), c["case"].get<std::string>().c_str());
        // The split sun's frame cost (sunset.exr has a sun): unsplit maps lack the sun's bits, the
        // split ones have the light, and its shadow in the second row.
        QVERIFY2(j.contains("hdriSun") && j["hdriSun"].contains("frames"), "hdriSun.frames");
        QCOMPARE(j["hdriSun"]["frames"].size(), size_t(2));
        for (const auto& f : j["hdriSun"]["frames"]) {
            const std::string absent = f["absentKey"].get<std::string>();
            const std::string present = f["presentKey"].get<std::string>();
            const bool shadows = f["feature"].get<std::string>() == "sun_light_and_shadows";
            QVERIFY(absent.find("USE_SUN_") == std::string::npos);
            QVERIFY(present.find("USE_SUN_LIGHT") != std::string::npos);
            QCOMPARE(present.find("USE_SUN_SHADOWS") != std::string::npos, shadows);
            QVERIFY(f["ratio"].get<double>() > 0.0);
        }
        QVERIFY(r.out.contains("IBL bake"));
    }

    void badOptionsNameTheProblem()
    {
        auto r = runLookbench({"bench", "--size", "64"});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("--size must be WxH"), qPrintable(r.err));
        r = runLookbench({"bench", "--frames", "0"});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("frames"), qPrintable(r.err));
        lookbench::test::TempDir dir;
        const std::string missing = dir.file("missing.exr");
        r = runLookbench({"bench", "--frames", "1", "--size", "32x32", "--hdri", QString::fromStdString(missing)});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains(QString::fromStdString(missing)), qPrintable(r.err));
    }
};

QTEST_GUILESS_MAIN(BenchCliTest)
#include "test_bench_cli.moc"
