#pragma once
// Entry points of the subcommands, one file each (command_<name>.cpp).

#include <QStringList>

namespace lookbench::cli {
int runBake(const QStringList& args);
int runBench(const QStringList& args);
int runExport(const QStringList& args);
int runGlInfo(const QStringList& args);
int runImport(const QStringList& args);
int runReport(const QStringList& args);
int runRender(const QStringList& args);
int runThumbnails(const QStringList& args);
int runTonemap(const QStringList& args);
int runTurntable(const QStringList& args);
} // namespace lookbench::cli
