// lookbench bake: HDRI -> irradiance, prefiltered specular mips, BRDF LUT, report (CONVENTIONS.md).
#include "cli/cli_support.h"
#include "cli/commands.h"

#include "ibl/bake_output.h"
#include "ibl/bake_validation.h"
#include "ibl/ibl_baker.h"
#include "math/sun_detection.h"
#include "math/sun_split.h"

#include <cstdio>

namespace lookbench::cli {
namespace {

void printTable(const std::vector<PassReport>& reports)
{
    std::printf("%-13s %-18s %8s %9s %12s %12s %11s\n", "pass", "resolution", "samples", "GPU ms", "max abs err",
                "RMS err", "max rel err");
    for (const auto& r : reports) {
        std::printf("%-13s %-18s %8lld %9.2f", r.name.c_str(), r.resolution.c_str(), r.samples, r.gpuMs);
        if (r.maxAbsError >= 0)
            std::printf(" %12.3e %12.3e %10.2f%%\n", r.maxAbsError, r.rmsError, 100.0 * r.maxRelError);
        else
            std::printf(" %12s %12s %11s\n", "-", "-", "-");
    }
}

} // namespace

int runBake(const QStringList& args)
{
    QCommandLineParser parser;
    parser.addOption({"hdri", "Lat-long HDRI to bake (.hdr, .exr, .tif, .png, .jpg).", "FILE"});
    parser.addOption({"out", "Folder for irradiance.exr, prefilter_<m>.exr, brdf_lut.exr, report.json.", "DIR"});
    parser.addOption({"cube-size", "Environment cube face size, a power of two (default 256).", "N"});
    parser.addOption({"prefilter-size", "Prefiltered cube face size at roughness 0 (default 128, at most the cube size).", "N"});
    parser.addOption({"samples", "GGX samples per prefilter texel at mip 1, doubling per coarser mip (default 64).", "N"});
    parser.addOption({"irradiance", "Irradiance method: sh9 (default) or convolution.", "METHOD"});
    parser.addOption({"split-sun", "Find the HDRI's sun and bake the maps without it (the sun, a directional light "
                                   "of its angular size, is written to report.json)."});
    parser.addOption({"force", "Write into a folder that holds other files too (they are kept; stale bake files "
                               "go). Without it such a folder is refused."});
    if (auto exit = parseOrExit(parser, "bake", args,
                                "Bake an HDRI's image-based lighting maps on the GPU and measure them against the "
                                "CPU reference."))
        return *exit;
    if (!parser.isSet("hdri") || !parser.isSet("out"))
        return fail("bake", "--hdri FILE and --out DIR are required (see 'lookbench bake --help')");

    BakeSettings settings;
    const auto cube = intOption(parser, "cube-size", settings.cubeSize, 8, 2048, "bake");
    if (!cube)
        return 1;
    settings.cubeSize = *cube;
    const auto prefilterSize = intOption(parser, "prefilter-size", std::min(settings.prefilterSize, settings.cubeSize), 4,
                                         2048, "bake");
    const auto samples = intOption(parser, "samples", settings.prefilterSamples, 1, 65536, "bake");
    if (!prefilterSize || !samples)
        return 1;
    settings.prefilterSize = *prefilterSize;
    settings.prefilterSamples = *samples;
    settings.irradianceSourceSize = std::min(settings.irradianceSourceSize, settings.cubeSize);
    if (parser.isSet("irradiance")) {
        const QString method = parser.value("irradiance");
        if (method == "sh9")
            settings.irradianceMethod = IrradianceMethod::SphericalHarmonics;
        else if (method == "convolution")
            settings.irradianceMethod = IrradianceMethod::CosineConvolution;
        else
            return fail("bake", "--irradiance must be sh9 or convolution, got '" + method + "'");
    }
    settings.splitSun = parser.isSet("split-sun"); // issue 22
    if (const std::string why = validateBakeSettings(settings); !why.empty())
        return fail("bake", QString::fromStdString(why));

    const std::string out = parser.value("out").toStdString();
    if (const std::string why = checkBakeFolder(out, parser.isSet("force")); !why.empty())
        return fail("bake", QString::fromStdString(why));

    BakeOutputInfo info;
    info.hdriPath = parser.value("hdri").toStdString();
    info.settings = settings;
    std::string error;
    const auto image = loadHdri(info.hdriPath, &info.load, &error);
    if (!image)
        return fail("bake", QString::fromStdString(error));
    for (const auto& note : info.load.notes)
        std::fprintf(stderr, "lookbench bake: %s: %s\n", info.hdriPath.c_str(), note.c_str());

    auto context = createContextOrReport("bake");
    if (!context)
        return 1;
    info.glRenderer = context->rendererName();
    try {
        ShaderLibrary shaders;
        IblBaker baker(shaders);
        std::vector<PassReport> reports;
        const EnvironmentMaps maps = baker.bake(*image, settings, &reports);
        // With the sun split off, the maps are measured against the image they were baked from.
        const HdrImage measured = maps.sun.present ? removeSun(*image, detectSun(*image)) : HdrImage{};
        measureBakeErrors(maps.sun.present ? measured : *image, maps, settings, reports);
        info.sun = maps.sun;
        info.sunDescription = maps.sunDescription;
        reports.push_back(measureBrdfLutError());
        if (const std::string e = writeBakeOutput(baker, maps, reports, info, out, parser.isSet("force"));
            !e.empty())
            return fail("bake", QString::fromStdString(e));
        std::printf("Baked %s (%dx%d) on %s\n", info.hdriPath.c_str(), image->width, image->height,
                    info.glRenderer.c_str());
        printTable(reports);
        if (settings.splitSun)
            std::printf("%s%s\n", maps.sunDescription.c_str(),
                        maps.sun.present ? " (split off: a directional light, not in the maps)" : "");
        std::printf("brdf_lut: computed at build time (%u visible-normal samples), costs nothing per HDRI;"
                    " error against a 2^18-sample half-vector reference.\n",
                    unsigned(reports.back().samples));
    } catch (const ShaderError& e) {
        return fail("bake", e.what());
    }
    return 0;
}

} // namespace lookbench::cli
