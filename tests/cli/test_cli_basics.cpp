// The binary's own surface: --help, --version, unknown options, a GL context with no display server.
#include "support/test_support.h"

#include <QTest>

using lookbench::test::runLookbench;

class CliBasicsTest : public QObject {
    Q_OBJECT
private slots:
    void versionMatchesProject()
    {
        const auto r = runLookbench({"--version"});
        QCOMPARE(r.exitCode, 0);
        QCOMPARE(r.out.trimmed(), QStringLiteral("lookbench " LOOKBENCH_VERSION));
    }
    void helpListsCommands()
    {
        const auto r = runLookbench({"--help"});
        QCOMPARE(r.exitCode, 0);
        QVERIFY(r.out.contains("bake"));
        QVERIFY(r.out.contains("gl-info"));
    }
    void glInfoWorksWithoutDisplay()
    {
        qunsetenv("DISPLAY");
        qunsetenv("WAYLAND_DISPLAY");
        const auto r = runLookbench({"gl-info"});
        QCOMPARE(r.exitCode, 0);
        QVERIFY2(r.out.contains("version:  4.") , qPrintable(r.out + r.err));
    }
    void unknownOptionIsUsageError()
    {
        const auto r = runLookbench({"gl-info", "--no-such-option"});
        QCOMPARE(r.exitCode, 1);
        QVERIFY(r.err.contains("no-such-option"));
    }
};

QTEST_GUILESS_MAIN(CliBasicsTest)
#include "test_cli_basics.moc"
