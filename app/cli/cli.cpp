#include "cli/cli.h"

#include "cli/commands.h"

#include <QCoreApplication>
#include <QGuiApplication>

#include <memory>

#include <cstdio>
#include <cstring>
#include <iterator>

namespace lookbench::cli {
namespace {

constexpr Command kCommands[] = {
    {"bake", "bake an HDRI's IBL maps (irradiance, prefiltered specular, BRDF LUT) to EXR files", runBake},
    {"report", "sweep sample counts and methods: error against run time as CSV and a PNG plot", runReport, true},
    {"gl-info", "print the headless OpenGL context Lookbench gets on this machine", runGlInfo},
    {"render", "render the preview scene (sphere, plane or glTF) headless to a PNG or EXR", runRender},
    {"tonemap", "run the display pass (exposure, tonemapper, sRGB/gamma/OCIO) on an image", runTonemap},
    {"thumbnails", "render the preset library's thumbnails under the fixed reference rig to PNGs", runThumbnails},
    {"bench", "measure bake, HDRI switch, frame times, shader compiles, GPU memory and stiff cases", runBench},
};

const Command* find(const char* name)
{
    for (const auto& c : kCommands)
        if (std::strcmp(c.name, name) == 0)
            return &c;
    return nullptr;
}

void printHelp()
{
    std::printf("Lookbench %s: material authoring and look development.\n\n"
                "Usage:\n  lookbench [MATERIAL.json]       open the editor\n"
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
    const char* first = argv[1];
    return find(first) || !std::strcmp(first, "--help") || !std::strcmp(first, "-h") ||
           !std::strcmp(first, "--version") || !std::strcmp(first, "-v");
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
