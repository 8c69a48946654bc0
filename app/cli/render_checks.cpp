#include "cli/render_checks.h"

#include "cli/cli_support.h"
#include "display/display_image.h"
#include "image/hdr_image.h"
#include "render/offscreen_frame.h"
#include "render/ray_scene.h"
#include "render/reference_renderer.h"
#include "render/scene_renderer.h"

#include <QFileInfo>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <new>

namespace lookbench::cli {
namespace {
const char* kCommand = "render";
constexpr int kMaxSpp = 1 << 20;
// The AOVs are ray cast on one CPU thread; 4096 x 4096 is 16M rays and 256 MB of floats.
constexpr int kMaxAovSide = 4096;
} // namespace

void addRenderCheckOptions(QCommandLineParser& parser)
{
    parser.addOption({"ground", "Show the ground plane under the object (8 times its width, at its lowest point)."});
    parser.addOption({"light-position", "World position of the point light, e.g. 2,3,2 (turns the light on).", "X,Y,Z"});
    parser.addOption({"shadows", "Real-time shadows of the point light (a shadow map with PCSS soft edges)."});
    parser.addOption({"light-size", "Radius of the point light for soft shadow edges, world units (default 0.05).", "R"});
    parser.addOption({"contact-occlusion", "The sphere darkens the environment lighting around it (the sky it hides)."});
    parser.addOption({"shadow-catcher", "The ground plane shows only the shadows over the background; with "
                                        "--transparent a PNG keeps only their alpha (needs the ground: --ground)."});
    parser.addOption({"specular", "How the environment's specular lobe is shaded: split-sum (one prefiltered "
                                  "lookup) or sampled (64 importance-sampled taps of the true lobe, closer to the "
                                  "reference; with a sun, add --split-sun). Default: the look's choice, else "
                                  "split-sum.",
                      "HOW"});
    parser.addOption({"split-sun", "Split the HDRI's sun off as a directional light of its angular size with a shadow "
                                   "map; the rest bakes without it (the reference still sees the whole HDRI)."});
    parser.addOption({"reference", "Render the Monte Carlo reference (environment and lights traced against the "
                                   "sphere, plane and model) instead of the real-time frame; prints samples, time "
                                   "and the RMS difference from the real-time frame."});
    parser.addOption({"spp", "Samples per pixel of --reference (default 256).", "N"});
    parser.addOption({"aov", "Write an AOV instead of the picture: position, normal, albedo or depth, ray cast "
                             "through pixel centres (one sample), as 32-bit float RGBA EXR with coverage in alpha.",
                      "KIND"});
}

std::optional<int> readRenderCheckOptions(const QCommandLineParser& parser, const std::string& format,
                                          RenderRequest& request, RenderChecks& checks)
{
    request.ground = parser.isSet("ground");
    if (parser.isSet("light-position")) {
        if (request.noLight)
            return fail(kCommand, "--light-position and --no-light contradict each other");
        request.lightPosition = parseVector3(parser.value("light-position").toStdString());
        if (!request.lightPosition)
            return fail(kCommand, "--light-position must be three numbers X,Y,Z (each within +-1e6), got '" +
                                      parser.value("light-position") + "'");
    }
    request.shadows = parser.isSet("shadows");
    request.contactOcclusion = parser.isSet("contact-occlusion");
    request.splitSun = parser.isSet("split-sun");
    if (parser.isSet("specular")) {
        const QString how = parser.value("specular");
        if (how != "split-sum" && how != "sampled")
            return fail(kCommand, "--specular must be split-sum or sampled, got '" + how + "'");
        request.sampledSpecular = how == "sampled";
    }
    if (parser.isSet("light-size")) {
        const auto size = doubleOption(parser, "light-size", 0.05, 0.0, 100.0, kCommand);
        if (!size)
            return 1;
        request.lightSize = float(*size);
    }
    if ((request.shadows || request.lightSize) && request.noLight)
        return fail(kCommand, "--shadows and --light-size need the point light: drop --no-light");
    checks.reference = parser.isSet("reference");
    request.shadowCatcher = parser.isSet("shadow-catcher");
    if (request.shadowCatcher && checks.reference)
        return fail(kCommand, "--shadow-catcher applies to the real-time frame: the reference draws the ground "
                              "itself; drop one of --shadow-catcher and --reference");
    if (parser.isSet("spp") && !checks.reference)
        return fail(kCommand, "--spp needs --reference");
    const auto spp = intOption(parser, "spp", 256, 1, kMaxSpp, kCommand);
    if (!spp)
        return 1;
    checks.samplesPerPixel = *spp;
    if (parser.isSet("aov")) {
        checks.aov = render::aovFromName(parser.value("aov").toStdString());
        if (!checks.aov)
            return fail(kCommand, "--aov must be position, normal, albedo or depth, got '" + parser.value("aov") + "'");
        if (checks.reference)
            return fail(kCommand, "--aov and --reference are different outputs: give one");
        if (format != "exr")
            return fail(kCommand, "--aov writes float EXR: the output must end in .exr");
        if (const auto size = sizeOption(parser, {800, 600}, kCommand);
            size && (size->width() > kMaxAovSide || size->height() > kMaxAovSide))
            return fail(kCommand, "--aov is ray cast on one CPU thread: at most " + QString::number(kMaxAovSide) + "x" +
                                      QString::number(kMaxAovSide) + ", got --size " + parser.value("size"));
    }
    return std::nullopt;
}

int writeAovImage(const RenderInputs& inputs, render::AovKind kind, int width, int height, const QString& out)
{
    const render::RayScene rays(inputs.scene, inputs.model ? &*inputs.model : nullptr);
    std::vector<float> rgba;
    try {
        rgba = render::renderAov(inputs.scene, rays, kind, width, height);
    } catch (const std::bad_alloc&) {
        return fail(kCommand, "--aov " + QString::number(width) + "x" + QString::number(height) +
                                  ": not enough memory for the image");
    }
    if (kind == render::AovKind::Albedo && !inputs.scene.material.textures[0].empty())
        std::fprintf(stderr, "lookbench render: --aov albedo: the base colour map is not sampled; the factor is written\n");
    const std::string error = render::writeRgbaFloatExr(out.toStdString(), width, height, rgba,
                                                        {{"lookbench:aov", render::aovName(kind)}});
    if (!error.empty())
        return fail(kCommand, QString::fromStdString(error));
    std::printf("Wrote the %s AOV %dx%d (%s, %zu model triangles) to %s\n", render::aovName(kind), width, height,
                inputs.description.c_str(), rays.bvh().triangles().size(), out.toUtf8().constData());
    return 0;
}

int renderReferenceStill(ShaderLibrary& shaders, SceneRenderer& renderer, const RenderInputs& inputs,
                         const RenderChecks& checks, render::OffscreenFrame& frame, const std::string& format,
                         const QString& out)
{
    ReferenceRenderer reference(shaders, renderer);
    ReferenceSettings settings;
    settings.maxSamplesPerPixel = checks.samplesPerPixel;
    settings.samplesPerFrame = std::min(settings.samplesPerFrame, checks.samplesPerPixel);
    reference.setSettings(settings);
    const auto start = std::chrono::steady_clock::now();
    int reported = 0;
    do {
        reference.render(inputs.scene, frame.target());
        const int quarter = reference.stats().samplesPerPixel * 4 / checks.samplesPerPixel;
        if (quarter > reported && quarter < 4)
            std::fprintf(stderr, "lookbench render: reference %d / %d spp\n", reference.stats().samplesPerPixel,
                         checks.samplesPerPixel);
        reported = quarter;
    } while (!reference.stats().converged);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    for (const auto& note : renderer.takeTextureNotes())
        std::fprintf(stderr, "lookbench render: %s\n", note.c_str());
    const auto problems = renderer.takeTextureErrors();
    for (std::size_t i = 1; i < problems.size(); ++i)
        std::fprintf(stderr, "lookbench render: %s\n", problems[i].c_str());
    if (!problems.empty())
        return fail(kCommand, QString::fromStdString(problems.front()));

    std::string error;
    if (format == "exr") {
        int w = 0, h = 0;
        std::vector<float> rgb = reference.readReferencePixels(&w, &h);
        const float scale = std::exp2(inputs.scene.display.exposureEV);
        for (float& v : rgb)
            v = std::isfinite(v) ? v * scale : 0.0f;
        error = writeExr(out.toStdString(), w, h, rgb.data(), false,
                         {{"lookbench:hdri", inputs.hdriPath},
                          {"lookbench:exposureEV", std::to_string(inputs.scene.display.exposureEV)},
                          {"lookbench:referenceSpp", std::to_string(reference.stats().samplesPerPixel)}});
    } else {
        const std::vector<float> rgb = frame.readRgb();
        error = writePng8(out.toStdString(), frame.target().width, frame.target().height, rgb.data());
    }
    if (!error.empty())
        return fail(kCommand, QString::fromStdString(error));
    const ReferenceStats& s = reference.stats();
    std::printf("Reference %d spp in %.2f s (%d frames), RMS vs real-time %.5f (%.2f %% luminance) over %.0f object "
                "pixels\n",
                s.samplesPerPixel, seconds, s.frames, s.rmsDifference, 100.0 * s.rmsRelativeDifference, s.objectPixels);
    std::printf("Rendered %dx%d (%s, %s) to %s\n", frame.target().width, frame.target().height,
                inputs.description.c_str(),
                QFileInfo(QString::fromStdString(inputs.hdriPath)).fileName().toUtf8().constData(),
                out.toUtf8().constData());
    return 0;
}

} // namespace lookbench::cli
