#include "cli/cli.h"

#include "cli/commands.h"

#include <QCoreApplication>
#include <QGuiApplication>

#include <memory>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iterator>
#include <string>
#include <vector>

namespace lookbench::cli {
namespace {

constexpr Command kCommands[] = {
    {"bake", "bake an HDRI's IBL maps (irradiance, prefiltered specular, BRDF LUT) to EXR files", runBake},
    {"report", "sweep sample counts and methods: error against run time as CSV and a PNG plot", runReport, true},
    {"gl-info", "print the headless OpenGL context Lookbench gets on this machine", runGlInfo},
    {"render", "render the preview scene (sphere, plane or glTF) headless to a PNG or EXR", runRender},
    {"tonemap", "run the display pass (exposure, tonemapper, sRGB/gamma/OCIO) on an image", runTonemap},
    {"export", "export a material as glTF 2.0 (.gltf), an archive (.zip) or a folder", runExport},
    {"import", "import a material from a .gltf, .glb or archive (.zip) as material JSON with its textures", runImport},
    {"thumbnails", "render the preset library's thumbnails under the fixed reference rig to PNGs", runThumbnails},
    {"turntable", "render PNG frames of the camera orbiting the subject once, for a presentation", runTurntable},
    {"bench", "measure bake, HDRI switch, frame times, shader compiles, GPU memory and stiff cases", runBench},
};

const Command* find(const char* name)
{
    for (const auto& c : kCommands)
        if (std::strcmp(c.name, name) == 0)
            return &c;
    return nullptr;
}

// Levenshtein distance, for "did you mean".
size_t editDistance(const std::string& a, const std::string& b)
{
    std::vector<size_t> row(b.size() + 1);
    for (size_t j = 0; j <= b.size(); ++j)
        row[j] = j;
    for (size_t i = 1; i <= a.size(); ++i) {
        size_t diagonal = row[0];
        row[0] = i;
        for (size_t j = 1; j <= b.size(); ++j) {
            const size_t above = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
            diagonal = above;
        }
    }
    return row[b.size()];
}

std::string commandNames()
{
    std::string names;
    for (const auto& c : kCommands)
        names += (names.empty() ? "" : ", ") + std::string(c.name);
    return names;
}

// The editor opens at most one document; anything else that is not a command is a mistyped one.
bool looksLikeDocument(const char* arg)
{
    std::error_code ec;
    return std::strchr(arg, '/') || std::strchr(arg, '.') || std::filesystem::exists(arg, ec);
}

int unknownCommand(const char* word)
{
    const bool option = word[0] == '-';
    std::string hint;
    size_t best = 3;
    for (const auto& c : kCommands)
        if (const size_t d = editDistance(word, c.name); d < best) {
            best = d;
            hint = std::string(" (did you mean '") + c.name + "'?)";
        }
    std::fprintf(stderr, "lookbench: unknown %s '%s'%s\nCommands: %s. See 'lookbench --help'.\n",
                 option ? "option" : "command", word, hint.c_str(), commandNames().c_str());
    return 2;
}

void printHelp()
{
    std::printf("Lookbench %s: material authoring and look development.\n\n"
                "Usage:\n  lookbench [MATERIAL.json | LOOK.lookbench]\n                                  open the editor\n"
                "  lookbench COMMAND [OPTIONS]     run headless (no display server needed)\n"
                "  lookbench COMMAND --help        options of one command\n\nCommands:\n",
                LOOKBENCH_VERSION);
    for (const auto& c : kCommands)
        std::printf("  %-12s %s\n", c.name, c.summary);
    std::printf("\nOptions:\n  -h, --help     this text\n  -v, --version  the version\n");
}

} // namespace

bool isCliInvocation(int argc, char** argv)
{
    if (argc < 2)
        return false;
    // `lookbench look.json` opens the editor; `lookbench rendr ...` or `lookbench --bogus` is an error.
    return argc > 2 || argv[1][0] == '-' || !looksLikeDocument(argv[1]);
}

int run(int argc, char** argv)
{
    const char* first = argv[1];
    if (!std::strcmp(first, "--help") || !std::strcmp(first, "-h")) {
        printHelp();
        return 0;
    }
    if (!std::strcmp(first, "--version") || !std::strcmp(first, "-v")) {
        std::printf("lookbench %s\n", LOOKBENCH_VERSION);
        return 0;
    }
    const Command* command = find(first);
    if (!command && first[0] != '-' && looksLikeDocument(first)) {
        std::fprintf(stderr, "lookbench: the editor opens one file; unexpected '%s' after '%s'\n", argv[2], first);
        return 2;
    }
    if (!command)
        return unknownCommand(first);
    // A core application only unless the command paints text: no display server is ever touched.
    std::unique_ptr<QCoreApplication> app;
    if (command->paintsText) {
        qputenv("QT_QPA_PLATFORM", "offscreen");
        app = std::make_unique<QGuiApplication>(argc, argv);
    } else {
        app = std::make_unique<QCoreApplication>(argc, argv);
    }
    QCoreApplication::setApplicationName("lookbench");
    QCoreApplication::setApplicationVersion(LOOKBENCH_VERSION);
    QStringList args = QCoreApplication::arguments().mid(2);
    return command->run(args);
}

} // namespace lookbench::cli
