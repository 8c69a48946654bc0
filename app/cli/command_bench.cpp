// lookbench bench: IBL bake per pass, HDRI switch, frame times of the benchmark scenes, shader
// compile time, GPU memory, pay-only-for-what-is-used features and stiff cases, as JSON and a table.
#include "cli/cli_support.h"
#include "cli/commands.h"

#include "bench/bench_runner.h"
#include "core/atomic_file.h"
#include "core/data_paths.h"
#include "gl/shader_library.h"

#include <QRegularExpression>
#include <QTemporaryDir>

#include <cstdio>
#include <cstdlib>

namespace lookbench::cli {
namespace {

const char* kCommand = "bench";

std::string medianRange(const nlohmann::json& s)
{
    char buf[96];
    std::snprintf(buf, sizeof buf, "%9.2f (%.2f-%.2f)", s["median"].get<double>(), s["min"].get<double>(),
                  s["max"].get<double>());
    return buf;
}

void printInteractiveLatency(const nlohmann::json& r)
{
    std::printf("\nInput to pixels while dragging: full frames against the interactive resolution, alternating\n"
                "(wall ms, median (min-max)):\n  %-10s %-10s %4s %6s %28s %28s %10s\n", "scene", "size", "msaa",
                "scale", "full frame", "interactive", "int./full");
    for (const auto& p : r["interactiveLatency"])
        std::printf("  %-10s %-10s %4d %6.3f %28s %28s %9.2fx\n", p["scene"].get<std::string>().c_str(),
                    p["size"].get<std::string>().c_str(), p["msaa"].get<int>(), p["reducedScale"].get<double>(),
                    medianRange(p["fullFrameMs"]).c_str(), medianRange(p["interactiveFrameMs"]).c_str(),
                    p["interactiveOverFull"].get<double>());
}

void printFeatures(const nlohmann::json& r)
{
    std::printf("\nFeatures (absent vs present at zero strength, wall ms; paired: off and on frame for frame):\n");
    for (const auto& f : r["features"]) {
        std::printf("  %-17s %s  vs %s  (x%.2f%s)", f["feature"].get<std::string>().c_str(),
                    medianRange(f["absent"]["wallMs"]).c_str(), medianRange(f["presentZeroStrength"]["wallMs"]).c_str(),
                    f["ratio"].get<double>(), f.value("paired", false) ? ", paired" : "");
        if (f.contains("bakeMs"))
            std::printf("  map bake %.1f ms (1M triangles: %.0f ms, moved %.0f ms)", f["bakeMs"].get<double>(),
                        f.value("bakeMillionTrianglesMs", 0.0), f.value("rebakeMillionTrianglesMs", 0.0));
        std::printf("\n");
    }
}

// Issue 22: the sun split judged in the shaded sphere (docs/hdri-sun.md).
void printHdriSun(const nlohmann::json& r)
{
    if (r["hdriSun"].contains("skipped")) {
        std::printf("\nHDRI sun split: not measured (%s)\n", r["hdriSun"]["skipped"].get<std::string>().c_str());
        return;
    }
    std::printf("\nHDRI sun split: real-time sphere against the reference, RMS relative luminance difference over\n"
                "the sphere's pixels (default bake; the reference's own noise beside it):\n");
    for (const auto& e : r["hdriSun"]["environments"])
        std::printf("  %-24s bake %.1f ms unsplit, %.1f ms split (x%.2f); %s\n",
                    e["environment"].get<std::string>().c_str(), e["bakeMsUnsplit"].get<double>(),
                    e["bakeMsSplit"].get<double>(), e["splitOverUnsplit"].get<double>(),
                    e["sun"].get<std::string>().c_str());
    std::printf("  %-24s %-10s %9s %9s %9s %9s\n", "environment", "material", "roughness", "unsplit", "split", "noise");
    for (const auto& row : r["hdriSun"]["rows"])
        std::printf("  %-24s %-10s %9.1f %8.2f%% %8.2f%% %8.2f%%\n", row["environment"].get<std::string>().c_str(),
                    row["material"].get<std::string>().c_str(), row["roughness"].get<double>(),
                    100.0 * row["rmsRelativeUnsplit"].get<double>(), 100.0 * row["rmsRelativeSplit"].get<double>(),
                    100.0 * row["referenceNoise"].get<double>());
    if (r["hdriSun"].contains("frames") && r["hdriSun"]["frames"].is_array()) {
        std::printf("  frame cost against the HDRI unsplit (paired, wall ms):\n");
        for (const auto& f : r["hdriSun"]["frames"])
            std::printf("  %-24s %s  vs %s  (x%.2f)\n", f["feature"].get<std::string>().c_str(),
                        medianRange(f["absentMs"]).c_str(), medianRange(f["presentMs"]).c_str(), f["ratio"].get<double>());
    }
}

void printSummary(const nlohmann::json& r)
{
    if (!r.contains("bake")) { // --only: the sections run
        if (r.contains("features"))
            printFeatures(r);
        if (r.contains("interactiveLatency"))
            printInteractiveLatency(r);
        if (r.contains("hdriSun"))
            printHdriSun(r);
        return;
    }
    const auto ms = [](const nlohmann::json& s) { return medianRange(s); };
    std::printf("GL: %s\n\nIBL bake (ms, median (min-max) over %d runs):\n",
                r["machine"]["glRenderer"].get<std::string>().c_str(), r["settings"]["frames"].get<int>());
    for (const auto& p : r["bake"]["passes"])
        std::printf("  %-22s %s\n", p["name"].get<std::string>().c_str(), ms(p["ms"]).c_str());
    std::printf("  %-22s %s\n", "total (fenced)", ms(r["bake"]["totalMs"]).c_str());
    std::printf("  %-22s %s\n", "HDRI switch -> lit", ms(r["hdriSwitch"]["totalMs"]).c_str());
    std::printf("  %-22s %9.2f (embedded table)\n", "BRDF LUT per HDRI", r["brdfLut"]["perHdriMs"].get<double>());
    std::printf("\nFrames (ms, median (min-max)):\n  %-15s %-10s %4s %28s %28s\n", "scene", "size", "msaa",
                "wall (glFinish)", "GPU (timer query)");
    for (const auto& f : r["frames"])
        std::printf("  %-15s %-10s %4d %28s %28s\n", f["scene"].get<std::string>().c_str(),
                    f["size"].get<std::string>().c_str(), f["msaa"].get<int>(), ms(f["wallMs"]).c_str(),
                    ms(f["gpuMs"]).c_str());
    std::printf("\nThe classic tutorial's 7x7 frame, rebuilt, alternating with our grid_7x7 frame for frame\n"
                "(wall ms, median (min-max)):\n  %-10s %4s %28s %28s %10s\n",
                "size", "msaa", "tutorial", "grid_7x7", "ours/tut.");
    for (const auto& t : r["tutorialFrames"])
        std::printf("  %-10s %4d %28s %28s %9.2fx\n", t["size"].get<std::string>().c_str(), t["msaa"].get<int>(),
                    ms(t["wallMs"]).c_str(), ms(t["grid7x7WallMs"]).c_str(), t["grid7x7OverTutorial"].get<double>());
    std::printf("\nScene (a) against (c), alternating frame for frame (wall ms, median (min-max)):\n"
                "  %-10s %4s %28s %28s %10s\n", "size", "msaa", "sphere", "grid_7x7", "grid/sph.");
    for (const auto& p : r["sphereVsGrid"])
        std::printf("  %-10s %4d %28s %28s %9.2fx\n", p["size"].get<std::string>().c_str(), p["msaa"].get<int>(),
                    ms(p["sphereWallMs"]).c_str(), ms(p["gridWallMs"]).c_str(), p["gridOverSphere"].get<double>());
    std::printf("\nDisplay shortcuts against the resolved HDR texture + display pass, alternating frame for frame\n"
                "(wall ms, median (min-max)):\n  %-15s %-10s %4s %-22s %28s %28s %10s\n", "scene", "size", "msaa",
                "shortcut", "HDR path", "shortcut", "short/HDR");
    for (const auto& p : r["displayPaths"])
        std::printf("  %-15s %-10s %4d %-22s %28s %28s %9.2fx\n", p["scene"].get<std::string>().c_str(),
                    p["size"].get<std::string>().c_str(), p["msaa"].get<int>(), p["shortcut"].get<std::string>().c_str(),
                    ms(p["hdrPathWallMs"]).c_str(), ms(p["shortcutWallMs"]).c_str(),
                    p["shortcutOverHdrPath"].get<double>());
    printFeatures(r);
    std::printf("\nStiff cases (1e5 sun bake %s ms, finite: %s):\n", ms(r["stiff"]["bakeMs"]).c_str(),
                r["stiff"]["bakeFinite"].get<bool>() ? "yes" : "NO");
    for (const auto& c : r["stiff"]["cases"])
        std::printf("  %-28s %s  finite: %s\n", c["case"].get<std::string>().c_str(), ms(c["wallMs"]).c_str(),
                    c["finite"].get<bool>() ? "yes" : "NO");
    std::printf("\nShader permutations: %.1f ms compile+link in all; IBL textures %.1f MiB\n",
                r["shaderCompile"]["totalCompileLinkMs"].get<double>(),
                double(r["gpuMemory"]["iblTotalBytes"].get<size_t>()) / (1024.0 * 1024.0));
    printInteractiveLatency(r);
    printHdriSun(r);
}

} // namespace

int runBench(const QStringList& args)
{
    QCommandLineParser parser;
    parser.addOption({"size", "Frame size WxH (default: both 1280x720 and 1920x1080).", "WxH"});
    parser.addOption({"frames", "Timed frames per measurement, and bake / HDRI switch repetitions (default 10).", "N"});
    parser.addOption({"hdri", "HDRI to bake and switch between (repeatable; default the shipped studio, sunset "
                              "and forest).",
                      "FILE"});
    parser.addOption({"json", "Write every measurement to this JSON file (atomically).", "OUT"});
    parser.addOption({"only", "Run only this section (interactiveLatency, features or hdriSun); repeatable.",
                      "SECTION"});
    if (auto exit = parseOrExit(parser, kCommand, args,
                                "Measure bake, HDRI switch, frame times, shader compilation, GPU memory and stiff "
                                "cases on this machine."))
        return *exit;
    if (parser.isSet("json") && !checkOutputOrReport(kCommand, parser.value("json")))
        return 1;

    bench::BenchOptions options;
    if (parser.isSet("size")) {
        const auto m = QRegularExpression(R"(^(\d{1,5})[xX](\d{1,5})$)").match(parser.value("size"));
        if (!m.hasMatch())
            return fail(kCommand, "--size must be WxH, e.g. 1280x720, got '" + parser.value("size") + "'");
        const int w = m.captured(1).toInt(), h = m.captured(2).toInt();
        if (w < 16 || h < 16 || w > 8192 || h > 8192)
            return fail(kCommand, "--size must be between 16x16 and 8192x8192");
        options.sizes = {{w, h}};
    }
    const auto frames = intOption(parser, "frames", options.frames, 1, 1000, kCommand);
    if (!frames)
        return 1;
    options.frames = *frames;
    for (const QString& section : parser.values("only"))
        options.only.push_back(section.toStdString());
    try {
        if (parser.isSet("hdri")) {
            for (const QString& h : parser.values("hdri"))
                options.hdris.push_back(h.toStdString());
        } else {
            for (const char* name : {"hdri/studio.exr", "hdri/sunset.exr", "hdri/forest.exr"})
                options.hdris.push_back(dataFile(name).string());
        }
    } catch (const std::exception& e) {
        return fail(kCommand, e.what());
    }
    QTemporaryDir work;
    if (!work.isValid())
        return fail(kCommand, "cannot create a temporary folder: " + work.errorString());
    options.workDir = work.path().toStdString();

    // Cold shader compiles are part of what is measured: Mesa's on-disk cache would hide them on
    // every run after the first. Set before the context exists; an explicit setting wins.
    setenv("MESA_SHADER_CACHE_DISABLE", "true", 0);
    auto context = createContextOrReport(kCommand);
    if (!context)
        return 1;
    options.glRenderer = context->rendererName();
    options.glVersion = context->versionString();
    try {
        const nlohmann::json report = bench::runBench(options);
        printSummary(report);
        if (parser.isSet("json")) {
            const std::string path = parser.value("json").toStdString();
            if (const std::string e = writeFileAtomically(path, report.dump(2) + "\n"); !e.empty())
                return fail(kCommand, QString::fromStdString(e));
            std::printf("\nWrote %s\n", path.c_str());
        }
    } catch (const std::exception& e) { // ShaderError included: its message names file and line
        return fail(kCommand, e.what());
    }
    return 0;
}

} // namespace lookbench::cli
