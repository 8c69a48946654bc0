#pragma once
// Entry points of the subcommands, one file each (command_<name>.cpp).

#include <QStringList>

namespace lookbench::cli {
int runGlInfo(const QStringList& args);
} // namespace lookbench::cli
