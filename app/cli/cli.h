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
};

} // namespace lookbench::cli
