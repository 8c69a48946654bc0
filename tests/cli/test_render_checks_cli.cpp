// `lookbench render --aov / --ground / --light-position / --reference / --specular` (issue 22) as a user
// runs it: AOV values against analytic geometry (sphere pixels lie on the sphere, normals are (p - c) / R,
// depth is the distance to the eye, the ground is the plane y = -1), a reference still with its
// numbers printed, and bad values refused with a message.
#include "render/aov_image.h"
#include "scene/camera.h"
#include "support/test_support.h"

#include <QFileInfo>
#include <QTest>

#include <cmath>

using namespace lookbench;
using namespace lookbench::test;

namespace {
using Image = ImageFile<float>;

Image aov(const TempDir& dir, const QString& kind, const QStringList& extra = {})
{
    const QString out = QString::fromStdString(dir.file(kind.toStdString() + ".exr"));
    QStringList args = {"render", "--size", "64x48", "--aov", kind, "--out", out};
    args += extra;
    const auto r = runLookbench(args);
    if (r.exitCode != 0)
        qWarning("%s", qPrintable(r.err));
    return readImageFloat(out.toStdString());
}
} // namespace

class RenderChecksCliTest : public QObject {
    Q_OBJECT
private slots:
    void initTestCase()
    {
        qunsetenv("DISPLAY");
        qunsetenv("WAYLAND_DISPLAY");
    }

    void positionAndNormalLieOnTheSphere()
    {
        TempDir dir;
        const Image p = aov(dir, "position"), n = aov(dir, "normal"), d = aov(dir, "depth");
        QCOMPARE(p.width, 64);
        QCOMPARE(p.channels, 4);
        QCOMPARE(n.channels, 4);
        const glm::vec3 eye = cameraPosition(Camera{}); // the default framing of the sphere
        int covered = 0, sky = 0;
        for (int y = 0; y < p.height; ++y)
            for (int x = 0; x < p.width; ++x) {
                const float a = p.at(x, y, 3);
                QVERIFY(a == 0.0f || a == 1.0f);
                if (a == 0.0f) {
                    ++sky;
                    QCOMPARE(p.at(x, y, 0), 0.0f);
                    continue;
                }
                ++covered;
                const glm::vec3 pos(p.at(x, y, 0), p.at(x, y, 1), p.at(x, y, 2));
                const glm::vec3 nor(n.at(x, y, 0), n.at(x, y, 1), n.at(x, y, 2));
                QVERIFY2(std::abs(glm::length(pos) - 1.0f) < 1e-3f, str(pos).constData()); // unit sphere at the origin
                QVERIFY2(glm::length(nor - pos) < 1e-3f, str(nor).constData());           // (p - c) / R
                QVERIFY(glm::dot(nor, eye - pos) > 0.0f);                                   // facing the eye
                QVERIFY(std::abs(d.at(x, y, 0) - glm::length(pos - eye)) < 1e-3f);
            }
        QVERIFY(covered > 300 && sky > 300);
        // The sphere's centre pixel column: the hit nearest the eye lies on the line to the centre.
        const glm::vec3 mid(p.at(32, 24, 0), p.at(32, 24, 1), p.at(32, 24, 2));
        QVERIFY(glm::length(glm::normalize(mid) - glm::normalize(eye)) < 0.05f);
    }

    void groundIsThePlaneUnderTheSphere()
    {
        TempDir dir;
        const Image p = aov(dir, "position", {"--ground"}), n = aov(dir, "normal", {"--ground"}),
                    a = aov(dir, "albedo", {"--ground"});
        QCOMPARE(p.width, 64);
        int ground = 0;
        for (int y = 0; y < p.height; ++y)
            for (int x = 0; x < p.width; ++x) {
                if (p.at(x, y, 3) == 0.0f)
                    continue;
                const glm::vec3 pos(p.at(x, y, 0), p.at(x, y, 1), p.at(x, y, 2));
                QVERIFY(std::abs(a.at(x, y, 0) - 0.8f) < 1e-6f); // the default material's base colour
                if (std::abs(glm::length(pos) - 1.0f) < 1e-3f)
                    continue; // the sphere
                ++ground;
                QVERIFY2(std::abs(pos.y + 1.0f) < 1e-4f, str(pos).constData()); // y = -1: under the unit sphere
                QVERIFY(std::abs(n.at(x, y, 1) - 1.0f) < 1e-6f);
            }
        QVERIFY(ground > 200);
    }

    void referenceStillPrintsItsNumbers()
    {
        TempDir dir;
        const QString out = QString::fromStdString(dir.file("ref.exr"));
        const auto r = runLookbench({"render", "--size", "24x24", "--samples", "1", "--reference", "--spp", "16",
                                     "--ground", "--light-position", "0,3,0", "--out", out});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QVERIFY2(r.out.contains("Reference 16 spp"), qPrintable(r.out));
        QVERIFY(r.out.contains("RMS vs real-time"));
        const Image img = readImageFloat(out.toStdString());
        QCOMPARE(img.width, 24);
        for (float v : img.px)
            QVERIFY(std::isfinite(v) && v >= 0.0f);
        QVERIFY(img.at(12, 12, 1) > 0.01f); // the sphere's centre is lit
    }

    // A PNG reference is the reference too, not the real-time frame under the reference's name.
    void referencePngIsTheReference()
    {
        TempDir dir;
        const QString ref = QString::fromStdString(dir.file("ref.png")), rt = QString::fromStdString(dir.file("rt.png"));
        const QStringList scene = {"render", "--size", "24x24", "--samples", "1", "--ground"};
        const auto r = runLookbench(scene + QStringList{"--reference", "--spp", "16", "--out", ref});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QVERIFY2(r.out.contains("Reference 16 spp"), qPrintable(r.out));
        QVERIFY(runLookbench(scene + QStringList{"--out", rt}).exitCode == 0);
        const auto a = readImageBytes(ref.toStdString()), b = readImageBytes(rt.toStdString());
        QCOMPARE(a.width, 24);
        QCOMPARE(a.px.size(), b.px.size());
        QVERIFY(a.px != b.px);
    }

    // --specular sampled shades a metal's reflections with the sampled lobe: a frame of its own,
    // finite; split-sum is the default.
    void specularChoosesTheLobe()
    {
        TempDir dir;
        TempDir materials;
        const std::string metal = materials.file("metal.json");
        QVERIFY(writeTextFile(metal, R"({"schemaVersion": 1, "name": "metal", "baseColor": [0.9, 0.6, 0.5], "metallic": 1,
                           "roughness": 0.5})"));
        const QStringList scene = {"render",     "--size",     "32x32", "--samples", "1", "--no-light",
                                   "--material", QString::fromStdString(metal)};
        Image frames[3];
        const QStringList choices[3] = {{}, {"--specular", "split-sum"}, {"--specular", "sampled"}};
        for (int i = 0; i < 3; ++i) {
            const QString out = QString::fromStdString(dir.file("f" + std::to_string(i) + ".exr"));
            const auto r = runLookbench(scene + choices[i] + QStringList{"--out", out});
            QVERIFY2(r.exitCode == 0, qPrintable(r.err));
            frames[i] = readImageFloat(out.toStdString());
            QCOMPARE(frames[i].width, 32);
            for (float v : frames[i].px)
                QVERIFY(std::isfinite(v));
        }
        QVERIFY(frames[0].px == frames[1].px);
        double diff = 0.0;
        for (size_t k = 0; k < frames[0].px.size(); ++k)
            diff = std::max(diff, double(std::abs(frames[2].px[k] - frames[0].px[k])));
        QVERIFY2(diff > 0.01, qPrintable(QString::number(diff)));
    }

    void badValuesAreRefused()
    {
        TempDir dir;
        const QString exr = QString::fromStdString(dir.file("x.exr")), png = QString::fromStdString(dir.file("x.png"));
        const struct {
            QStringList args;
            const char* message;
        } cases[] = {
            {{"--aov", "colour", "--out", exr}, "--aov must be"},
            {{"--aov", "depth", "--out", png}, "must end in .exr"},
            {{"--aov", "depth", "--reference", "--out", exr}, "give one"},
            {{"--spp", "8", "--out", exr}, "--spp needs --reference"},
            {{"--reference", "--spp", "0", "--out", exr}, "spp"},
            {{"--light-position", "1,2", "--out", exr}, "three numbers"},
            {{"--light-position", "1,2,nan", "--out", exr}, "three numbers"},
            {{"--light-position", "1,2,3", "--no-light", "--out", exr}, "contradict"},
            {{"--reference", "--transparent", "--out", png}, "do not apply"},
            {{"--reference", "--supersample", "2", "--out", png}, "do not apply"},
            {{"--aov", "depth", "--size", "5000x64", "--out", exr}, "at most 4096x4096"},
            {{"--specular", "ggx", "--out", exr}, "--specular must be split-sum or sampled"},
        };
        for (const auto& c : cases) {
            const auto r = runLookbench(QStringList{"render", "--size", "8x8"} + c.args);
            QVERIFY2(r.exitCode == 1, qPrintable(c.args.join(' ')));
            QVERIFY2(r.err.contains(c.message), qPrintable(r.err));
        }
        QVERIFY(!QFileInfo::exists(exr) && !QFileInfo::exists(png));
    }
};

QTEST_APPLESS_MAIN(RenderChecksCliTest)
#include "test_render_checks_cli.moc"
