#include "cli/cli_support.h"
#include "cli/commands.h"


#include <cstdio>

namespace lookbench::cli {

int runGlInfo(const QStringList& args)
{
    QCommandLineParser parser;
    if (auto exit = parseOrExit(parser, "gl-info", args, "Print the headless OpenGL context on this machine."))
        return *exit;
    auto context = createContextOrReport("gl-info");
    if (!context)
        return 1;
    std::printf("route:    %s\nrenderer: %s\nversion:  %s\n", context->route().c_str(),
                context->rendererName().c_str(), context->versionString().c_str());
    return 0;
}

} // namespace lookbench::cli
