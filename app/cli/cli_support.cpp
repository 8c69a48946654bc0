#include "cli/cli_support.h"

#include "core/atomic_file.h"

#include <QCoreApplication>
#include <QRegularExpression>

#include <cstdio>

namespace lookbench::cli {

int fail(const QString& command, const QString& message)
{
    std::fprintf(stderr, "lookbench %s: %s\n", qPrintable(command), qPrintable(message));
    return 1;
}

std::optional<int> parseOrExit(QCommandLineParser& parser, const QString& command, const QStringList& args,
                               const QString& description, bool takesPositional)
{
    parser.setApplicationDescription(description);
    const QCommandLineOption help({"h", "help"}, "Show this help.");
    parser.addOption(help);
    QStringList full = args;
    full.prepend("lookbench " + command);
    if (!parser.parse(full)) {
        fail(command, parser.errorText() + " (see 'lookbench " + command + " --help')");
        return 1;
    }
    if (!takesPositional && !parser.positionalArguments().isEmpty() && !parser.isSet(help)) {
        fail(command, "unexpected argument '" + parser.positionalArguments().constFirst() + "' (see 'lookbench " +
                          command + " --help')");
        return 1;
    }
    if (parser.isSet(help)) {
        // Qt names the binary's path in the usage line; users type "lookbench <command>".
        QString help = parser.helpText();
        help.replace(QCoreApplication::arguments().constFirst(), "lookbench " + command);
        std::printf("%s", qPrintable(help));
        return 0;
    }
    return std::nullopt;
}

bool checkOutputOrReport(const QString& command, const QString& path)
{
    const std::string why = checkOutputFile(path.toStdString());
    if (!why.empty())
        fail(command, (path.isEmpty() ? QString("the output") : path) + ": " + QString::fromStdString(why));
    return why.empty();
}

std::unique_ptr<HeadlessContext> createContextOrReport(const QString& command)
{
    std::string error;
    auto context = HeadlessContext::create(&error);
    if (!context)
        fail(command, QString::fromStdString(error));
    return context;
}

std::optional<int> intOption(const QCommandLineParser& parser, const QString& name, int fallback, int min, int max,
                             const QString& command)
{
    if (!parser.isSet(name))
        return fallback;
    bool ok = false;
    const int value = parser.value(name).toInt(&ok);
    if (!ok || value < min || value > max) {
        fail(command, QString("--%1 must be an integer in [%2, %3], got '%4'").arg(name).arg(min).arg(max)
                          .arg(parser.value(name)));
        return std::nullopt;
    }
    return value;
}

std::optional<double> doubleOption(const QCommandLineParser& parser, const QString& name, double fallback,
                                   double min, double max, const QString& command)
{
    if (!parser.isSet(name))
        return fallback;
    bool ok = false;
    const double value = parser.value(name).toDouble(&ok);
    if (!ok || !(value >= min && value <= max)) {
        fail(command, QString("--%1 must be a number in [%2, %3], got '%4'").arg(name).arg(min).arg(max)
                          .arg(parser.value(name)));
        return std::nullopt;
    }
    return value;
}

std::optional<QSize> sizeOption(const QCommandLineParser& parser, QSize fallback, const QString& command)
{
    if (!parser.isSet("size"))
        return fallback;
    const auto m = QRegularExpression(R"(^(\d{1,5})[xX](\d{1,5})$)").match(parser.value("size"));
    if (!m.hasMatch()) {
        fail(command, "--size must be WxH, e.g. 800x600, got '" + parser.value("size") + "'");
        return std::nullopt;
    }
    const QSize size(m.captured(1).toInt(), m.captured(2).toInt());
    if (size.width() < 1 || size.height() < 1 || size.width() > 16384 || size.height() > 16384) {
        fail(command, "--size must be between 1x1 and 16384x16384, got '" + parser.value("size") + "'");
        return std::nullopt;
    }
    return size;
}

std::optional<int> msaaSamplesOption(const QCommandLineParser& parser, int fallback, const QString& command)
{
    const auto samples = intOption(parser, "samples", fallback, 1, 8, command);
    if (samples && *samples != 1 && *samples != 2 && *samples != 4 && *samples != 8) {
        fail(command, "--samples must be 1, 2, 4 or 8, got '" + parser.value("samples") + "'");
        return std::nullopt;
    }
    return samples;
}

} // namespace lookbench::cli
