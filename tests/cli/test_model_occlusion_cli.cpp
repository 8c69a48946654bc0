// `lookbench render --contact-occlusion` with a model (issue 22, bake thread): the model's ground
// occlusion map is baked on the renderer's worker, and the headless render waits for it. A render with
// the term is darker on the ground than one without (so the frame had the map: had it not waited, it
// would have drawn none), and two runs write the same pixels, bit for bit.
#include "support/test_support.h"

#include <QTest>

using namespace lookbench;
using namespace lookbench::test;

class ModelOcclusionCliTest : public QObject {
    Q_OBJECT

    static ProcessResult render(const QString& out, bool contact)
    {
        QStringList args{"render", "--geometry", QString::fromStdString(testDataPath("scene_red_quad.gltf")),
                         "--ground", "--no-light", "--size", "64x48", "--samples", "1", "--out", out};
        if (contact)
            args << "--contact-occlusion";
        return runLookbench(args);
    }

private slots:
    void initTestCase()
    {
        qunsetenv("DISPLAY");
        qunsetenv("WAYLAND_DISPLAY");
    }

    void renderWaitsForTheBakeAndRepeatsItself()
    {
        TempDir dir;
        const std::string a = dir.file("a.exr"), b = dir.file("b.exr"), off = dir.file("off.exr");
        for (const auto& [path, contact] : {std::pair{a, true}, std::pair{b, true}, std::pair{off, false}}) {
            const ProcessResult r = render(QString::fromStdString(path), contact);
            QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        }
        const ImageFile<float> with = readImageFloat(a), again = readImageFloat(b), without = readImageFloat(off);
        QVERIFY(with.px == again.px); // the same pixels, bit for bit (the file's header holds a time)
        QCOMPARE(with.width, 64);
        QCOMPARE(without.width, 64);
        int darker = 0, brighter = 0;
        for (int y = 0; y < with.height; ++y)
            for (int x = 0; x < with.width; ++x) {
                const float p = with.at(x, y, 1), q = without.at(x, y, 1);
                darker += p < q * 0.98f;
                brighter += p > q * 1.001f + 1e-6f;
            }
        qInfo("%d pixels darker with the model's occlusion, %d brighter", darker, brighter);
        QVERIFY(darker > 40);
        QCOMPARE(brighter, 0);
    }
};

QTEST_MAIN(ModelOcclusionCliTest)
#include "test_model_occlusion_cli.moc"
