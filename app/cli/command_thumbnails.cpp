// lookbench thumbnails DIR: every preset rendered under the fixed thumbnail rig (renderer/preview) to
// DIR/<id>.png. Every preset file and texture is checked before any GL work, so a bad input exits 1
// naming the file and nothing is written; each PNG is written atomically.
#include "cli/cli_support.h"
#include "cli/commands.h"

#include "display/display_image.h"
#include "material/material_json.h"
#include "material/preset_library.h"
#include "preview/preset_folder.h"
#include "preview/thumbnail_renderer.h"

#include <QDir>

#include <cstdio>

namespace lookbench::cli {
namespace {

const char* kCommand = "thumbnails";

struct LoadedPreset {
    PresetEntry entry;
    MaterialDocument document;
};

} // namespace

int runThumbnails(const QStringList& args)
{
    QCommandLineParser parser;
    parser.addPositionalArgument("DIR", "Folder to write <preset id>.png into (created if missing).");
    parser.addOption({"size", "Thumbnail edge in pixels, 8 to 2048 (default 128).", "N"});
    parser.addOption({"presets", "Render the presets in this folder (<id>.json files or <id>/<id>.json folders) "
                                 "instead of the built-in library.",
                      "DIR"});
    if (auto exit = parseOrExit(parser, kCommand, args,
                                "Render preset thumbnails under the fixed reference rig (studio.exr, EV 0, PBR "
                                "Neutral, sphere), one PNG per preset.", true))
        return *exit;
    const QStringList positional = parser.positionalArguments();
    if (positional.size() != 1)
        return fail(kCommand, "exactly one output folder DIR is required (see 'lookbench thumbnails --help')");
    const QString outDir = positional.front();
    const auto size = intOption(parser, "size", 128, 8, 2048, kCommand);
    if (!size)
        return 1;

    std::string error;
    const std::vector<PresetEntry> entries = parser.isSet("presets")
                                                 ? presetsInFolder(parser.value("presets").toStdString(), &error)
                                                 : builtInPresets(&error);
    if (entries.empty())
        return fail(kCommand, QString::fromStdString(error));
    std::vector<LoadedPreset> presets;
    for (const PresetEntry& entry : entries) {
        auto document = loadMaterial(entry.jsonPath, &error);
        if (!document)
            return fail(kCommand, QString::fromStdString(error));
        if (!document->missingTextures.empty())
            return fail(kCommand, QString::fromStdString(entry.jsonPath.string() + ": " +
                                                         describeMissingTexture(document->missingTextures.front())));
        presets.push_back({entry, std::move(*document)});
    }
    if (!QDir().mkpath(outDir))
        return fail(kCommand, outDir + ": cannot create the folder");

    auto context = createContextOrReport(kCommand);
    if (!context)
        return 1;
    std::unique_ptr<ThumbnailStudio> studio = ThumbnailStudio::create(&error);
    if (!studio)
        return fail(kCommand, QString::fromStdString(error));
    for (const LoadedPreset& preset : presets) {
        const auto image = studio->render(preset.document, *size, &error);
        if (!image)
            return fail(kCommand, QString::fromStdString(error));
        const QString out = QDir(outDir).filePath(QString::fromStdString(preset.entry.id) + ".png");
        error = writePng8(out.toStdString(), image->size, image->size, image->rgb.data());
        if (!error.empty())
            return fail(kCommand, QString::fromStdString(error));
        std::printf("%s\n", out.toUtf8().constData());
    }
    std::printf("Rendered %zu thumbnails (%dx%d, %s) to %s\n", presets.size(), *size, *size,
                studio->hdriPath().c_str(), outDir.toUtf8().constData());
    return 0;
}

} // namespace lookbench::cli
