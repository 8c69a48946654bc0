// lookbench export --material M.json --to OUT: the material for other tools. OUT ending in .gltf is a
// glTF 2.0 sphere carrying it (with .bin and textures beside it), .glb the same as one binary file,
// .mtlx a MaterialX 1.39 document (textures beside it), .zip a self-contained archive, and
// anything else a folder (material.json + textures/). The material and its textures are checked
// before anything is written; every file is written atomically.
#include "cli/cli_support.h"
#include "cli/commands.h"

#include "core/data_paths.h"
#include "core/file_names.h"
#include "gltf/material_gltf.h"
#include "material/material_archive.h"
#include "material/material_json.h"
#include "material/materialx_export.h"

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace lookbench::cli {
namespace {
const char* kCommand = "export";
} // namespace

int runExport(const QStringList& args)
{
    QCommandLineParser parser;
    parser.addOption({"material", "Material JSON to export.", "M.json"});
    parser.addOption({"to",
                      "Output: OUT.gltf (glTF 2.0 with .bin and textures beside it), OUT.glb (binary glTF, "
                      "textures inside), OUT.mtlx (MaterialX 1.39, textures beside it), OUT.zip (archive) "
                      "or a folder (material.json + textures/).",
                      "OUT"});
    if (auto exit =
            parseOrExit(parser, kCommand, args, "Export a material as glTF 2.0, MaterialX, an archive or a folder."))
        return *exit;
    if (!parser.isSet("material") || !parser.isSet("to"))
        return fail(kCommand, "--material M.json and --to OUT are both required (see 'lookbench export --help')");
    const std::string input = parser.value("material").toStdString();
    const std::filesystem::path out = parser.value("to").toStdString();
    if (isInDataFolders(out))
        return fail(kCommand, QString::fromStdString(out.string() + ": inside Lookbench's own data folder, whose "
                                                                    "presets are read-only; export elsewhere"));

    std::string error;
    std::vector<std::string> notes;
    auto document = loadMaterial(input, &error);
    if (!document)
        return fail(kCommand, QString::fromStdString(error));
    if (!document->missingTextures.empty())
        return fail(kCommand,
                    QString::fromStdString(input + ": " + describeMissingTexture(document->missingTextures.front())));

    const std::string ext = lowerExtension(out.string());
    std::error_code ec;
    const bool folder = std::filesystem::is_directory(out, ec) || ext.empty();
    if (!folder && !checkOutputOrReport(kCommand, QString::fromStdString(out.string())))
        return 1;
    if (folder)
        error = exportMaterialFolder(*document, out);
    else if (ext == ".gltf")
        error = exportMaterialGltf(*document, out);
    else if (ext == ".glb")
        error = exportMaterialGlb(*document, out);
    else if (ext == ".mtlx")
        error = exportMaterialX(*document, out, &notes);
    else if (ext == ".zip")
        error = exportMaterialArchive(*document, out);
    else
        return fail(kCommand, QString::fromStdString(out.string() + ": unknown output type '" + ext +
                                                     "' (use .gltf, .glb, .mtlx, .zip or a folder)"));
    if (!error.empty())
        return fail(kCommand, QString::fromStdString(error));
    std::printf("Exported %s to %s\n", document->material.name.c_str(), out.c_str());
    // What the format has no place for, so a script's log says what the other tool will not show.
    for (const std::string& note : notes)
        std::printf("note: %s\n", note.c_str());
    return 0;
}

} // namespace lookbench::cli
