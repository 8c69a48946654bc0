// lookbench import IN.gltf|IN.glb|IN.zip --out DIR [--material-index N]: a material from another tool
// as DIR/<name>.json with its textures in DIR/<name>_textures/. Everything is read and checked in a
// staging folder inside DIR first (removed afterwards, and on an interrupt); every file is written
// atomically, and an archive entry that would land outside the staging folder refuses the import.
#include "cli/cli_support.h"
#include "cli/commands.h"

#include "core/atomic_file.h"
#include "core/file_names.h"
#include "core/interrupt_cleanup.h"
#include "gltf/material_gltf.h"
#include "material/material_archive.h"
#include "material/material_json.h"

#include <QDir>

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>

namespace lookbench::cli {
namespace {
namespace fs = std::filesystem;
const char* kCommand = "import";

// A file name from a material name: letters, digits, '-' and '_' kept (lower-cased), runs of
// anything else become one '_'; `fallback` when nothing is left.
std::string fileStem(const std::string& name, const std::string& fallback)
{
    std::string stem;
    for (unsigned char c : name) {
        if (std::isalnum(c) || c == '-' || c == '_')
            stem += char(std::tolower(c));
        else if (!stem.empty() && stem.back() != '_')
            stem += '_';
    }
    while (!stem.empty() && stem.back() == '_')
        stem.pop_back();
    if (stem.size() > 100)
        stem.resize(100);
    return stem.empty() ? fallback : stem;
}

// "0 \"Gold\", 1 (unnamed)": the materials of a file, for the message that asks to choose one.
std::string listMaterials(const std::vector<std::string>& names)
{
    std::string list;
    for (size_t i = 0; i < names.size(); ++i)
        list += (i ? ", " : "") + std::to_string(i) + (names[i].empty() ? " (unnamed)" : " \"" + names[i] + "\"");
    return list;
}
} // namespace

int runImport(const QStringList& args)
{
    QCommandLineParser parser;
    parser.addPositionalArgument("IN", "A .gltf or .glb file, or a material archive (.zip).");
    parser.addOption({"out", "Folder to write <name>.json and <name>_textures/ into (created if missing).", "DIR"});
    parser.addOption({"material-index", "Which material of a glTF file (required when it has several).", "N"});
    if (auto exit = parseOrExit(parser, kCommand, args,
                                "Import a material from glTF 2.0 or a material archive as a Lookbench material.", true))
        return *exit;
    if (parser.positionalArguments().size() != 1 || !parser.isSet("out"))
        return fail(kCommand, "one input IN and --out DIR are required (see 'lookbench import --help')");
    const fs::path input = parser.positionalArguments().front().toStdString();
    const fs::path outDir = parser.value("out").toStdString();
    const std::string ext = lowerExtension(input);
    const bool gltf = ext == ".gltf" || ext == ".glb";
    if (!gltf && ext != ".zip")
        return fail(kCommand, QString::fromStdString(input.string() + ": unknown input type '" + ext +
                                                     "' (use .gltf, .glb or .zip)"));
    if (!gltf && parser.isSet("material-index"))
        return fail(kCommand, "--material-index applies to glTF files only");

    std::string error;
    int index = 0;
    if (gltf) {
        const auto names = gltfMaterialNames(input, &error);
        if (!names)
            return fail(kCommand, QString::fromStdString(error));
        if (names->empty())
            return fail(kCommand, QString::fromStdString(input.string() + ": the file has no materials"));
        const auto chosen = intOption(parser, "material-index", -1, 0, int(names->size()) - 1, kCommand);
        if (!chosen)
            return 1;
        if (*chosen < 0 && names->size() > 1)
            return fail(kCommand, QString::fromStdString(input.string() + " has " + std::to_string(names->size()) +
                                                         " materials: " + listMaterials(*names) +
                                                         "; choose one with --material-index N"));
        index = std::max(*chosen, 0);
    }
    if (!QDir().mkpath(QString::fromStdString(outDir.string())))
        return fail(kCommand, QString::fromStdString(outDir.string() + ": cannot create the folder"));

    const fs::path staging = outDir / (".lookbench-import-" + std::to_string(::getpid()));
    CleanupOnInterrupt cleanup(staging);
    std::optional<MaterialDocument> document =
        gltf ? importGltfMaterial(input, index, &error, staging / "extracted")
             : importMaterialArchive(input, staging / "archive", &error);
    if (document && !document->missingTextures.empty()) {
        error = input.string() + ": " + describeMissingTexture(document->missingTextures.front());
        document.reset();
    }
    fs::path jsonPath;
    if (document) {
        const std::string stem = fileStem(document->material.name, fileStem(nameWithoutExtension(input), "material"));
        jsonPath = outDir / (stem + ".json");
        if (const std::string why = checkOutputFile(jsonPath); !why.empty())
            error = jsonPath.string() + ": " + why;
        else
            error = exportMaterialWithTextures(*document, jsonPath, stem + "_textures");
    }
    std::error_code ec;
    fs::remove_all(staging, ec);
    if (!error.empty())
        return fail(kCommand, QString::fromStdString(error));
    std::printf("Imported %s from %s to %s\n", document->material.name.c_str(), input.c_str(), jsonPath.c_str());
    return 0;
}

} // namespace lookbench::cli
