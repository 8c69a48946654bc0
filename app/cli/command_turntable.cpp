// lookbench turntable: N PNG frames of the camera orbiting the subject once (frame_0000.png ...), for
// a presentation or a video encoder. The scene is set up as `lookbench render` sets it up
// (cli/render_inputs.h: a look and the options beside it); each frame is written atomically, so an
// interrupted run leaves whole frames only.
#include "cli/cli_support.h"
#include "cli/commands.h"
#include "cli/render_inputs.h"

#include "ibl/ibl_baker.h"
#include "render/scene_renderer.h"
#include "render/tiled_export.h"

#include <QDir>
#include <QFileInfo>

#include <cmath>
#include <cstdio>

namespace lookbench::cli {
namespace {

const char* kCommand = "turntable";
constexpr int kMaxFrames = 3600;

// frame_0000.png ...: four digits cover kMaxFrames, so names sort in frame order.
QString frameName(int index)
{
    return QString("frame_%1.png").arg(index, 4, 10, QChar('0'));
}

} // namespace

int runTurntable(const QStringList& args)
{
    QCommandLineParser parser;
    parser.addOption({"look", "A saved look (.lookbench): HDRI, camera (the orbit starts there), lights, objects, "
                              "model, display settings and material.",
                      "FILE"});
    parser.addOption({"material", "Material JSON to shade with (overrides the look's).", "M.json"});
    parser.addOption({"hdri", "Lat-long HDRI to light with (overrides the look's).", "FILE"});
    parser.addOption({"geometry", "sphere (default), plane, or a .gltf / .glb file.", "WHAT"});
    parser.addOption({"frames", "Frames in one full turn (1.." + QString::number(kMaxFrames) + ", default 36).", "N"});
    parser.addOption({"size", "Frame size in pixels, WxH (default 800x600, at most 8192x8192).", "WxH"});
    parser.addOption({"samples", "MSAA samples (1, 2, 4, 8; default 4).", "N"});
    parser.addOption({"out", "Folder for frame_0000.png ... (created if missing; existing frames are replaced).",
                      "DIR"});
    if (auto exit = parseOrExit(parser, kCommand, args,
                                "Render a turntable: the camera orbits the subject once about the vertical axis, "
                                "one PNG per frame."))
        return *exit;
    if (!parser.isSet("out"))
        return fail(kCommand, "--out DIR is required (see 'lookbench turntable --help')");
    const auto frames = intOption(parser, "frames", 36, 1, kMaxFrames, kCommand);
    const auto samples = msaaSamplesOption(parser, 4, kCommand);
    const auto size = sizeOption(parser, {800, 600}, kCommand);
    if (!frames || !samples || !size)
        return 1;
    const int width = size->width(), height = size->height();
    if (const std::string why = render::checkExportSettings({width, height}); !why.empty())
        return fail(kCommand, "--size: " + QString::fromStdString(why));

    const QString outDir = parser.value("out");
    if (QFileInfo(outDir).exists() && !QFileInfo(outDir).isDir())
        return fail(kCommand, outDir + ": is a file, not a folder");
    if (!QDir().mkpath(outDir))
        return fail(kCommand, outDir + ": cannot create the folder");

    RenderRequest request;
    auto given = [&](const char* name) {
        return parser.isSet(name) ? std::optional(parser.value(name).toStdString()) : std::nullopt;
    };
    request.look = given("look");
    request.material = given("material");
    request.hdri = given("hdri");
    request.geometry = given("geometry");
    if (parser.isSet("samples"))
        request.samples = *samples;
    request.aspect = float(width) / float(height);
    std::string error;
    auto inputs = gatherRenderInputs(request, &error);
    if (!inputs)
        return fail(kCommand, QString::fromStdString(error));
    for (const auto& note : inputs->notes)
        std::fprintf(stderr, "lookbench turntable: %s\n", note.c_str());

    auto context = createContextOrReport(kCommand);
    if (!context)
        return 1;
    try {
        ShaderLibrary shaders;
        IblBaker baker(shaders);
        BakeSettings bakeSettings;
        bakeSettings.splitSun = inputs->scene.environment.splitSun; // the look's (issue 22)
        auto environment = std::make_shared<EnvironmentMaps>(baker.bake(inputs->hdri, bakeSettings));
        SceneRenderer renderer(shaders); // before its GL objects' context goes away
        renderer.setEnvironment(environment);
        if (inputs->ocioConfig)
            renderer.setOcioConfig(inputs->ocioConfig);
        if (inputs->model)
            renderer.setModel(std::make_shared<const ModelData>(std::move(*inputs->model)));
        SceneDescription scene = inputs->scene;
        const float startYaw = scene.camera.yawDegrees;
        for (int i = 0; i < *frames; ++i) {
            // The camera turns once, counter-clockwise seen from above, in equal steps; frame N would
            // repeat frame 0, so a looping video has no stutter.
            scene.camera.yawDegrees = float(std::fmod(double(startYaw) + 360.0 * i / *frames, 360.0));
            render::TiledExport frame(renderer, scene, {width, height});
            while (frame.renderNextTile()) {
            }
            const QString path = QDir(outDir).filePath(frameName(i));
            error = frame.error().empty() ? frame.writePng(path.toStdString()) : frame.error();
            if (!error.empty())
                return fail(kCommand, QString::fromStdString(error));
        }
        for (const auto& note : renderer.takeTextureNotes())
            std::fprintf(stderr, "lookbench turntable: %s\n", note.c_str());
        std::printf("Rendered %d frames of %dx%d (%s) to %s\n", *frames, width, height, inputs->description.c_str(),
                    QDir(outDir).filePath("frame_*.png").toUtf8().constData());
    } catch (const std::exception& e) {
        return fail(kCommand, e.what());
    }
    return 0;
}

} // namespace lookbench::cli
