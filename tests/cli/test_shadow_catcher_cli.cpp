// `lookbench render --shadow-catcher` (issue 22) as a user runs it: a transparent PNG keeps the sphere
// opaque, the ground's shadow as black with its opacity and the rest of the ground transparent; the
// option needs the ground and is refused with the reference, each with a message.
#include "support/test_support.h"

#include <QTest>

using namespace lookbench;
using namespace lookbench::test;

class ShadowCatcherCliTest : public QObject {
    Q_OBJECT
private slots:
    void initTestCase()
    {
        qunsetenv("DISPLAY");
        qunsetenv("WAYLAND_DISPLAY");
    }

    void transparentPngKeepsOnlyTheShadow()
    {
        TempDir dir;
        const std::string out = dir.file("catcher.png");
        const auto r = runLookbench({"render", "--ground", "--light-position", "0.8,3,0.5", "--shadows",
                                     "--shadow-catcher", "--transparent", "--size", "96x72", "--samples", "1",
                                     "--out", QString::fromStdString(out)});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        const ImageFile<std::uint8_t> img = readImageBytes(out);
        QCOMPARE(img.width, 96);
        QCOMPARE(img.channels, 4);
        int clear = 0, opaque = 0, shadow = 0, colouredPartial = 0;
        for (int y = 0; y < img.height; ++y)
            for (int x = 0; x < img.width; ++x) {
                const int a = img.at(x, y, 3), rgb = img.at(x, y, 0) + img.at(x, y, 1) + img.at(x, y, 2);
                clear += a == 0;
                opaque += a == 255;
                shadow += a > 128 && rgb == 0; // the umbra: black, mostly opaque
                colouredPartial += a > 0 && a < 255 && rgb > 3 * 2;
            }
        qInfo("%d transparent, %d opaque, %d shadow pixels, %d partial with colour (the sphere's edge)", clear,
              opaque, shadow, colouredPartial);
        QVERIFY(clear > img.width * img.height / 4); // sky and the unshadowed ground (the sphere fills 70 %)
        for (int x = 0; x < img.width; ++x)
            QCOMPARE(int(img.at(x, 0, 3)), 0); // the top row is sky
        QVERIFY(opaque > 200);                       // the sphere
        QVERIFY(shadow > 30);
        QVERIFY(colouredPartial < 40);
    }

    void refusedWithoutTheGroundOrWithTheReference()
    {
        TempDir dir;
        const QString out = QString::fromStdString(dir.file("x.png"));
        auto r = runLookbench({"render", "--shadow-catcher", "--size", "16x16", "--out", out});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("--shadow-catcher") && r.err.contains("--ground"), qPrintable(r.err));
        const QString exr = QString::fromStdString(dir.file("x.exr"));
        r = runLookbench({"render", "--ground", "--shadow-catcher", "--reference", "--size", "16x16", "--out", exr});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("--reference"), qPrintable(r.err));
        QVERIFY(readFileBytes(dir.file("x.png")).empty());
        QVERIFY(readFileBytes(dir.file("x.exr")).empty());
    }
};

QTEST_MAIN(ShadowCatcherCliTest)
#include "test_shadow_catcher_cli.moc"
