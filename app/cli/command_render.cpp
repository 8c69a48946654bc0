// lookbench render: one frame of the scene renderer, headless, to PNG (display-encoded) or EXR
// (scene-linear). Every input file is checked before the GL work starts; a bad one exits 1 naming it.
// The scene comes from a saved look (--look) and the options given beside it, which override the
// look's values as a farm script expects (cli/render_inputs.h).
#include "cli/cli_support.h"
#include "cli/commands.h"
#include "cli/render_checks.h"
#include "cli/render_inputs.h"

#include "core/file_names.h"
#include "display/display_image.h"
#include "ibl/ibl_baker.h"
#include "render/offscreen_frame.h"
#include "render/scene_renderer.h"
#include "render/tiled_export.h"

#include <QFileInfo>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace lookbench::cli {
namespace {

const char* kCommand = "render";

QString tonemapperList()
{
    QStringList names;
    for (int t = int(Tonemapper::Linear); t <= int(Tonemapper::Hable); ++t)
        names << QString::fromUtf8(tonemapperName(Tonemapper(t)).data(), int(tonemapperName(Tonemapper(t)).size()));
    return names.join(", ");
}

std::string lowerSuffix(const QString& path)
{
    const std::string ext = lowerExtension(path.toStdString());
    return ext.empty() ? ext : ext.substr(1);
}

// The scene target holds half floats: values beyond the half range (and NaN) are set explicitly, and
// counted, rather than left to the EXR writer. Returns how many channel values changed.
long long clampToHalfRange(std::vector<float>& rgb)
{
    constexpr float kHalfMax = 65504.0f;
    long long changed = 0;
    for (float& v : rgb) {
        const float kept = std::isnan(v) ? 0.0f : std::clamp(v, -kHalfMax, kHalfMax);
        changed += kept != v || std::isnan(v);
        v = kept;
    }
    return changed;
}

// Samples and size this GL can allocate for the frame, checked before anything is allocated.
// `samplesSource` names where the count came from ("--samples", "<look>: options.msaaSamples").
std::string checkFrameLimits(int width, int height, int samples, const std::string& samplesSource)
{
    const render::FrameLimits limits = render::currentFrameLimits();
    const int sampleLimit = limits.maxSamples;
    if (samples > sampleLimit)
        return samplesSource + " " + std::to_string(samples) + ": this GL allows at most " + std::to_string(sampleLimit);
    const int sideX = limits.maxWidth, sideY = limits.maxHeight;
    if (width > sideX || height > sideY)
        return "--size " + std::to_string(width) + "x" + std::to_string(height) + ": this GL's framebuffers reach " +
               std::to_string(sideX) + "x" + std::to_string(sideY);
    return {};
}

// The PNG path: tiles of at most render::kPreferredTileSide render pixels (fewer where the GL's limit
// is lower), with progress on stderr when there is more than one.
int renderPngInTiles(SceneRenderer& renderer, const RenderInputs& inputs, const QString& out,
                     const render::ExportSettings& settings)
{
    render::TiledExport image(renderer, inputs.scene, settings);
    const bool report = image.tileCount() > 1;
    while (image.renderNextTile())
        if (report)
            std::fprintf(stderr, "lookbench render: tile %d of %d\n", image.tilesDone(), image.tileCount());
    for (const auto& note : renderer.takeTextureNotes())
        std::fprintf(stderr, "lookbench render: %s\n", note.c_str());
    const auto problems = renderer.takeTextureErrors();
    for (const auto& problem : problems)
        std::fprintf(stderr, "lookbench render: %s\n", problem.c_str());
    if (!image.error().empty())
        return fail(kCommand, QString::fromStdString(image.error()));
    if (const std::string error = image.writePng(out.toStdString()); !error.empty())
        return fail(kCommand, QString::fromStdString(error));
    std::string extras;
    if (settings.supersample > 1)
        extras += ", " + std::to_string(settings.supersample) + "x" + std::to_string(settings.supersample) +
                  " supersampled";
    if (settings.transparent)
        extras += ", transparent";
    std::printf("Rendered %dx%d (%s, %s%s) to %s\n", settings.width, settings.height, inputs.description.c_str(),
                QFileInfo(QString::fromStdString(inputs.hdriPath)).fileName().toUtf8().constData(), extras.c_str(),
                out.toUtf8().constData());
    return 0;
}

} // namespace

int runRender(const QStringList& args)
{
    QCommandLineParser parser;
    parser.addOption({"look", "A saved look (.lookbench) to render: its HDRI, camera (used as saved, never re-framed), "
                              "lights, objects and model, display settings, MSAA and material. The options below, "
                              "given with it, override the look's values.",
                      "FILE"});
    parser.addOption({"material", "Material JSON to shade with (default: the look's, else the built-in grey material).",
                      "M.json"});
    parser.addOption({"hdri", "Lat-long HDRI to light with (default: the look's, else the shipped studio.exr).", "FILE"});
    parser.addOption({"geometry", "sphere (default), plane, or a .gltf / .glb file; replaces the look's objects.", "WHAT"});
    parser.addOption({"tonemapper", "Display tonemapper: " + tonemapperList() + " (default pbr-neutral).", "NAME"});
    parser.addOption({"exposure", "Camera exposure in EV (2^EV multiplier, default 0).", "EV"});
    parser.addOption({"size", "Image size in pixels, WxH (default 800x600). PNG: up to 8192x8192, drawn in tiles "
                              "where the GPU's limit needs it; EXR: up to the GPU's framebuffer limit.",
                      "WxH"});
    parser.addOption({"samples", "MSAA samples (1, 2, 4, 8; default 4).", "N"});
    parser.addOption({"supersample", "PNG only: render N x N samples per pixel (1..4, default 1) and box-filter "
                                     "them in scene-linear light before the display transform.",
                      "N"});
    parser.addOption({"transparent", "PNG only: no background; alpha from coverage (straight alpha, RGBA PNG)."});
    parser.addOption({"no-light", "Leave the point lights off (image-based lighting only)."});
    parser.addOption({"out", "Output: .png (exposure, tonemapper, sRGB: what the viewport shows) or .exr "
                             "(scene-linear RGB times 2^exposure, no tonemapper, as 16-bit half floats: the "
                             "scene target's precision; values beyond 65504 are clamped and counted). Written "
                             "atomically.",
                      "OUT"});
    addRenderCheckOptions(parser); // issue 22: --ground, --light-position, --reference, --spp, --aov
    if (auto exit = parseOrExit(parser, kCommand, args,
                                "Render the preview scene (sphere, plane or glTF model), or a saved look, headless "
                                "to an image."))
        return *exit;
    if (!parser.isSet("out"))
        return fail(kCommand, "--out OUT.png|OUT.exr is required (see 'lookbench render --help')");
    const QString out = parser.value("out");
    const std::string format = lowerSuffix(out);
    if (format != "png" && format != "exr")
        return fail(kCommand, out + ": the output must end in .png or .exr");
    if (!checkOutputOrReport(kCommand, out))
        return 1;

    const auto size = sizeOption(parser, {800, 600}, kCommand);
    if (!size)
        return 1;
    const int width = size->width(), height = size->height();
    const auto exposure = doubleOption(parser, "exposure", 0.0, -30.0, 30.0, kCommand);
    const auto samples = msaaSamplesOption(parser, 4, kCommand);
    const auto supersample = intOption(parser, "supersample", 1, 1, render::kMaxSupersample, kCommand);
    if (!exposure || !samples || !supersample)
        return 1;
    const bool transparent = parser.isSet("transparent");
    if (format == "exr" && (transparent || *supersample != 1))
        return fail(kCommand, out + ": --transparent and --supersample apply to .png output only");
    if (format == "png" && (width > render::kMaxExportSide || height > render::kMaxExportSide))
        return fail(kCommand, "--size " + QString::number(width) + "x" + QString::number(height) +
                                  ": a PNG is at most " + QString::number(render::kMaxExportSide) + "x" +
                                  QString::number(render::kMaxExportSide));

    RenderRequest request;
    auto given = [&](const char* name) {
        return parser.isSet(name) ? std::optional(parser.value(name).toStdString()) : std::nullopt;
    };
    request.look = given("look");
    request.material = given("material");
    request.hdri = given("hdri");
    request.geometry = given("geometry");
    if (parser.isSet("exposure"))
        request.exposureEV = float(*exposure);
    if (parser.isSet("samples"))
        request.samples = *samples;
    request.noLight = parser.isSet("no-light");
    request.aspect = float(width) / float(height);
    RenderChecks checks;
    if (const auto exit = readRenderCheckOptions(parser, format, request, checks))
        return *exit;
    if (parser.isSet("tonemapper")) {
        request.tonemapper = tonemapperFromName(parser.value("tonemapper").toStdString());
        if (!request.tonemapper)
            return fail(kCommand, "unknown tonemapper '" + parser.value("tonemapper") + "' (one of " +
                                      tonemapperList() + ")");
    }
    std::string error;
    auto inputs = gatherRenderInputs(request, &error);
    if (!inputs)
        return fail(kCommand, QString::fromStdString(error));
    for (const auto& note : inputs->notes)
        std::fprintf(stderr, "lookbench render: %s\n", note.c_str());
    const SceneDescription& scene = inputs->scene;
    if (checks.aov)
        return writeAovImage(*inputs, *checks.aov, width, height, out); // ray cast on the CPU: no GL
    if (checks.reference && (transparent || *supersample != 1))
        return fail(kCommand, "--reference renders one frame: --transparent and --supersample do not apply");
    const bool tiled = format == "png" && !checks.reference;

    auto context = createContextOrReport(kCommand);
    if (!context)
        return 1;
    // A PNG goes through tiles (render/tiled_export.h), so only the sample count limits it.
    if (const std::string why = checkFrameLimits(tiled ? 1 : width, tiled ? 1 : height,
                                                 scene.options.msaaSamples, inputs->samplesSource);
        !why.empty())
        return fail(kCommand, QString::fromStdString(why));
    try {
        ShaderLibrary shaders;
        IblBaker baker(shaders);
        BakeSettings bakeSettings;
        bakeSettings.splitSun = scene.environment.splitSun; // --split-sun or the look's (issue 22)
        auto environment = std::make_shared<EnvironmentMaps>(baker.bake(inputs->hdri, bakeSettings));
        if (bakeSettings.splitSun)
            std::fprintf(stderr, "lookbench render: %s: %s\n", inputs->hdriPath.c_str(),
                         environment->sunDescription.c_str());
        // The renderer goes first: its GL objects must die while the context is current.
        SceneRenderer renderer(shaders);
        renderer.setEnvironment(environment);
        if (inputs->ocioConfig)
            renderer.setOcioConfig(inputs->ocioConfig);
        if (inputs->model)
            renderer.setModel(std::make_shared<const ModelData>(std::move(*inputs->model)));

        if (checks.reference) {
            render::OffscreenFrame frame(width, height);
            return renderReferenceStill(shaders, renderer, *inputs, checks, frame, format, out);
        }
        if (tiled)
            return renderPngInTiles(renderer, *inputs, out, {width, height, *supersample, transparent});
        render::OffscreenFrame frame(width, height);
        renderer.render(scene, frame.target());
        for (const auto& note : renderer.takeTextureNotes())
            std::fprintf(stderr, "lookbench render: %s\n", note.c_str());
        const auto problems = renderer.takeTextureErrors();
        for (size_t i = 1; i < problems.size(); ++i)
            std::fprintf(stderr, "lookbench render: %s\n", problems[i].c_str());
        if (!problems.empty())
            return fail(kCommand, QString::fromStdString(problems.front()));

        // The EXR: one untiled frame, scene-linear.
        int w = 0, h = 0;
        std::vector<float> rgb = renderer.readHdrPixels(&w, &h);
        const float scale = std::exp2(scene.display.exposureEV);
        for (float& v : rgb)
            v *= scale;
        if (const long long clamped = clampToHalfRange(rgb); clamped > 0)
            std::fprintf(stderr, "lookbench render: %s: clamped %lld channel values beyond the half-float range "
                                 "(65504) or NaN\n", out.toUtf8().constData(), clamped);
        std::vector<std::pair<std::string, std::string>> attributes = {
            {"lookbench:hdri", inputs->hdriPath}, {"lookbench:exposureEV", std::to_string(scene.display.exposureEV)}};
        if (!inputs->lookPath.empty())
            attributes.emplace_back("lookbench:look", inputs->lookPath);
        error = writeExr(out.toStdString(), w, h, rgb.data(), true, attributes);
        if (!error.empty())
            return fail(kCommand, QString::fromStdString(error));
        std::printf("Rendered %dx%d (%s, %s) to %s\n", width, height, inputs->description.c_str(),
                    QFileInfo(QString::fromStdString(inputs->hdriPath)).fileName().toUtf8().constData(),
                    out.toUtf8().constData());
    } catch (const std::exception& e) { // ShaderError included: its message names file and line
        return fail(kCommand, e.what());
    }
    return 0;
}

} // namespace lookbench::cli
