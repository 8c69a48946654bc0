#pragma once
// The headless command line. Each subcommand lives in its own command_<name>.cpp and is listed in
// cli.cpp's table. Errors go to stderr and give exit status 1; usage errors too (with a hint).

#include <QStringList>

namespace lookbench::cli {

// True when argv names a subcommand or --help/--version, i.e. no editor window is wanted.
bool isCliInvocation(int argc, char** argv);
int run(int argc, char** argv);

// One subcommand: `args` excludes the program and subcommand names.
struct Command {
    const char* name;
    const char* summary;
    int (*run)(const QStringList& args);
    // Draws text into images (plots): needs a QGuiApplication, made on Qt's offscreen platform so no
    // display server is touched (Lookbench's GL never goes through Qt's platform either way).
    bool paintsText = false;
};

} // namespace lookbench::cli
