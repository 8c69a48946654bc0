#pragma once
// Shared pieces of the subcommands: option parsing with --help, error reporting, the GL context.

#include "gl/headless_context.h"

#include <QCommandLineParser>
#include <QSize>
#include <QString>

#include <memory>
#include <optional>
#include <string>

namespace lookbench::cli {

// Prints "lookbench <command>: <message>" to stderr; returns 1 so callers can `return fail(...)`.
int fail(const QString& command, const QString& message);

// Parses `args` for `command`. Returns 0 to continue, or the exit status to return at once
// (0 after --help, 1 after a usage error, which is printed). A command that declares no positional
// arguments refuses any (a stray word is a mistake, not something to ignore).
std::optional<int> parseOrExit(QCommandLineParser& parser, const QString& command, const QStringList& args,
                               const QString& description, bool takesPositional = false);

// An output file the command will write: fails (printing "<path>: <reason>") when it cannot be
// written, before any work is done.
bool checkOutputOrReport(const QString& command, const QString& path);

// The headless GL 4.5 context, or nullptr after printing why none could be made.
std::unique_ptr<HeadlessContext> createContextOrReport(const QString& command);

// Reads an integer option, printing a usage error if it is not an integer in [min, max].
std::optional<int> intOption(const QCommandLineParser& parser, const QString& name, int fallback, int min, int max,
                             const QString& command);
std::optional<double> doubleOption(const QCommandLineParser& parser, const QString& name, double fallback,
                                   double min, double max, const QString& command);
// Reads --size WxH (each side 1..16384), printing a usage error otherwise.
std::optional<QSize> sizeOption(const QCommandLineParser& parser, QSize fallback, const QString& command);
// Reads --samples: an MSAA count of 1, 2, 4 or 8.
std::optional<int> msaaSamplesOption(const QCommandLineParser& parser, int fallback, const QString& command);

} // namespace lookbench::cli
