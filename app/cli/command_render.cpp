// lookbench render: one frame of the scene renderer, headless, to PNG (display-encoded) or EXR
// (scene-linear). Every input file is checked before the GL work starts; a bad one exits 1 naming it.
#include "cli/cli_support.h"
#include "cli/commands.h"

#include "core/data_paths.h"
#include "core/file_names.h"
#include "display/display_image.h"
#include "gltf/gltf_loader.h"
#include "ibl/ibl_baker.h"
#include "image/hdr_image.h"
#include "material/material_json.h"
#include "render/offscreen_frame.h"
#include "render/scene_renderer.h"
#include "scene/camera.h"
#include "scene/transform.h"

#include <QFileInfo>
#include <QRegularExpression>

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
std::string checkFrameLimits(int width, int height, int samples)
{
    const render::FrameLimits limits = render::currentFrameLimits();
    const int sampleLimit = limits.maxSamples;
    if (samples > sampleLimit)
        return "--samples " + std::to_string(samples) + ": this GL allows at most " + std::to_string(sampleLimit);
    const int sideX = limits.maxWidth, sideY = limits.maxHeight;
    if (width > sideX || height > sideY)
        return "--size " + std::to_string(width) + "x" + std::to_string(height) + ": this GL's framebuffers reach " +
               std::to_string(sideX) + "x" + std::to_string(sideY);
    return {};
}

// Places the camera for the chosen geometry: the sphere fills most of the frame, the plane is seen
// from 35 degrees above, a model is framed by its world bounds.
void frameScene(SceneDescription& scene, const ModelData* model, float aspect)
{
    if (model) {
        glm::vec3 lo, hi;
        transformBounds(toMatrix(scene.objects.modelTransform), model->boundsMin, model->boundsMax, &lo, &hi);
        frameBounds(scene.camera, lo, hi, aspect);
    } else if (scene.objects.showPlane) {
        scene.camera.target = scene.objects.planeTransform.position;
        scene.camera.pitchDegrees = 35.0f;
        scene.camera.distance = 3.0f;
    }
}

} // namespace

int runRender(const QStringList& args)
{
    QCommandLineParser parser;
    parser.addOption({"material", "Material JSON to shade with (default: the built-in grey material).", "M.json"});
    parser.addOption({"hdri", "Lat-long HDRI to light with (default: the shipped studio.exr).", "FILE"});
    parser.addOption({"geometry", "sphere (default), plane, or a .gltf / .glb file.", "WHAT"});
    parser.addOption({"tonemapper", "Display tonemapper: " + tonemapperList() + " (default pbr-neutral).", "NAME"});
    parser.addOption({"exposure", "Camera exposure in EV (2^EV multiplier, default 0).", "EV"});
    parser.addOption({"size", "Image size in pixels, WxH (default 800x600).", "WxH"});
    parser.addOption({"samples", "MSAA samples (1, 2, 4, 8; default 4).", "N"});
    parser.addOption({"no-light", "Leave the point light off (image-based lighting only)."});
    parser.addOption({"out", "Output: .png (exposure, tonemapper, sRGB: what the viewport shows) or .exr "
                             "(scene-linear RGB times 2^exposure, no tonemapper, as 16-bit half floats: the "
                             "scene target's precision; values beyond 65504 are clamped and counted). Written "
                             "atomically.",
                      "OUT"});
    if (auto exit = parseOrExit(parser, kCommand, args,
                                "Render the preview scene (sphere, plane or glTF model) headless to an image."))
        return *exit;
    if (!parser.isSet("out"))
        return fail(kCommand, "--out OUT.png|OUT.exr is required (see 'lookbench render --help')");
    const QString out = parser.value("out");
    const std::string format = lowerSuffix(out);
    if (format != "png" && format != "exr")
        return fail(kCommand, out + ": the output must end in .png or .exr");
    if (!checkOutputOrReport(kCommand, out))
        return 1;

    int width = 800, height = 600;
    if (parser.isSet("size")) {
        const auto m = QRegularExpression(R"(^(\d{1,5})[xX](\d{1,5})$)").match(parser.value("size"));
        if (!m.hasMatch())
            return fail(kCommand, "--size must be WxH, e.g. 800x600, got '" + parser.value("size") + "'");
        width = m.captured(1).toInt();
        height = m.captured(2).toInt();
        if (width < 1 || height < 1 || width > 16384 || height > 16384)
            return fail(kCommand, "--size must be between 1x1 and 16384x16384");
    }
    const auto exposure = doubleOption(parser, "exposure", 0.0, -30.0, 30.0, kCommand);
    const auto samples = intOption(parser, "samples", 4, 1, 8, kCommand);
    if (!exposure || !samples)
        return 1;
    if (*samples != 1 && *samples != 2 && *samples != 4 && *samples != 8)
        return fail(kCommand, "--samples must be 1, 2, 4 or 8, got '" + parser.value("samples") + "'");

    SceneDescription scene;
    scene.display.exposureEV = float(*exposure);
    scene.options.msaaSamples = *samples;
    scene.light.enabled = !parser.isSet("no-light");
    if (parser.isSet("tonemapper")) {
        const auto t = tonemapperFromName(parser.value("tonemapper").toStdString());
        if (!t)
            return fail(kCommand, "unknown tonemapper '" + parser.value("tonemapper") + "' (one of " +
                                      tonemapperList() + ")");
        scene.display.tonemapper = *t;
    }

    std::string error;
    if (parser.isSet("material")) {
        const auto doc = loadMaterial(parser.value("material").toStdString(), &error);
        if (!doc)
            return fail(kCommand, QString::fromStdString(error));
        if (!doc->missingTextures.empty())
            return fail(kCommand, parser.value("material") + ": " +
                                      QString::fromStdString(describeMissingTexture(doc->missingTextures.front())));
        scene.material = doc->material;
    }

    const QString geometry = parser.isSet("geometry") ? parser.value("geometry") : "sphere";
    std::optional<ModelData> model;
    if (geometry == "plane") {
        scene.objects.showSphere = false;
        scene.objects.showPlane = true;
    } else if (geometry != "sphere") {
        const std::string suffix = lowerSuffix(geometry);
        if (suffix != "gltf" && suffix != "glb")
            return fail(kCommand, "--geometry must be sphere, plane or a .gltf/.glb file, got '" + geometry + "'");
        model = loadGltf(geometry.toStdString(), GltfLoadOptions{}, &error);
        if (!model)
            return fail(kCommand, QString::fromStdString(error));
        for (const auto& w : model->warnings)
            std::fprintf(stderr, "lookbench render: %s\n", w.c_str());
        scene.objects.showSphere = false;
        scene.objects.showModel = true;
        scene.objects.modelPath = geometry.toStdString();
        // A material given on the command line is what the user wants to see on the model.
        scene.objects.applyMaterialToModel = parser.isSet("material");
    }

    frameScene(scene, model ? &*model : nullptr, float(width) / float(height));

    std::string hdriPath;
    try {
        hdriPath = parser.isSet("hdri") ? parser.value("hdri").toStdString() : dataFile("hdri/studio.exr").string();
    } catch (const std::exception& e) {
        return fail(kCommand, e.what());
    }
    scene.environment.hdriPath = parser.isSet("hdri") ? hdriPath : std::string();
    HdrLoadReport loadReport;
    const auto hdri = loadHdri(hdriPath, &loadReport, &error);
    if (!hdri)
        return fail(kCommand, QString::fromStdString(error));
    for (const auto& note : loadReport.notes)
        std::fprintf(stderr, "lookbench render: %s: %s\n", hdriPath.c_str(), note.c_str());

    auto context = createContextOrReport(kCommand);
    if (!context)
        return 1;
    if (const std::string why = checkFrameLimits(width, height, *samples); !why.empty())
        return fail(kCommand, QString::fromStdString(why));
    try {
        ShaderLibrary shaders;
        IblBaker baker(shaders);
        auto environment = std::make_shared<EnvironmentMaps>(baker.bake(*hdri, BakeSettings{}));
        // The renderer goes first: its GL objects must die while the context is current.
        SceneRenderer renderer(shaders);
        renderer.setEnvironment(environment);
        if (model)
            renderer.setModel(std::make_shared<const ModelData>(std::move(*model)));

        render::OffscreenFrame frame(width, height);
        renderer.render(scene, frame.target());
        for (const auto& note : renderer.takeTextureNotes())
            std::fprintf(stderr, "lookbench render: %s\n", note.c_str());
        const auto problems = renderer.takeTextureErrors();
        for (size_t i = 1; i < problems.size(); ++i)
            std::fprintf(stderr, "lookbench render: %s\n", problems[i].c_str());
        if (!problems.empty())
            return fail(kCommand, QString::fromStdString(problems.front()));

        std::vector<float> rgb;
        if (format == "exr") {
            int w = 0, h = 0;
            rgb = renderer.readHdrPixels(&w, &h);
            const float scale = std::exp2(scene.display.exposureEV);
            for (float& v : rgb)
                v *= scale;
            if (const long long clamped = clampToHalfRange(rgb); clamped > 0)
                std::fprintf(stderr, "lookbench render: %s: clamped %lld channel values beyond the half-float range "
                                     "(65504) or NaN\n", out.toUtf8().constData(), clamped);
            error = writeExr(out.toStdString(), w, h, rgb.data(), true,
                             {{"lookbench:hdri", hdriPath}, {"lookbench:exposureEV", std::to_string(*exposure)}});
        } else {
            rgb = frame.readRgb();
            error = writePng8(out.toStdString(), width, height, rgb.data());
        }
        if (!error.empty())
            return fail(kCommand, QString::fromStdString(error));
        std::printf("Rendered %dx%d (%s, %s) to %s\n", width, height, geometry.toUtf8().constData(),
                    QFileInfo(QString::fromStdString(hdriPath)).fileName().toUtf8().constData(),
                    out.toUtf8().constData());
    } catch (const std::exception& e) { // ShaderError included: its message names file and line
        return fail(kCommand, e.what());
    }
    return 0;
}

} // namespace lookbench::cli
