// `lookbench bake` and `lookbench report` as a user runs them: files per CONVENTIONS.md, report.json,
// the printed table, and clear failures.
#include "support/test_support.h"

#include <OpenImageIO/imageio.h>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTest>

#include <filesystem>

using lookbench::test::readFileBytes;
using lookbench::test::runLookbench;
using lookbench::test::TempDir;

namespace {
struct Exr {
    int width = 0, height = 0;
    std::vector<float> rgb;
    std::string roughness;
};
Exr readExr(const std::string& path)
{
    Exr e;
    auto in = OIIO::ImageInput::open(path);
    if (!in)
        return e;
    e.width = in->spec().width;
    e.height = in->spec().height;
    e.roughness = in->spec().get_string_attribute("lookbench:roughness");
    e.rgb.resize(size_t(e.width) * e.height * 3);
    in->read_image(0, 0, 0, 3, OIIO::TypeDesc::FLOAT, e.rgb.data());
    return e;
}
} // namespace

class BakeCliTest : public QObject {
    Q_OBJECT
private slots:
    void bakeWritesConventionFiles()
    {
        TempDir out;
        const auto r = runLookbench({"bake", "--hdri", QString::fromStdString(lookbench::test::resourcePath("hdri/studio.exr")),
                                     "--out", QString::fromStdString(out.path()), "--cube-size", "64", "--prefilter-size", "32"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QVERIFY(r.out.contains("pass") && r.out.contains("GPU ms") && r.out.contains("prefilter_3"));

        const Exr irradiance = readExr(out.file("irradiance.exr"));
        QCOMPARE(irradiance.width, 128);
        QCOMPARE(irradiance.height, 64);
        // 32 -> levels 0..3 (down to 4x4 faces): roughness m / 3, lat-long 4x2 faces wide.
        for (int m = 0; m < 4; ++m) {
            const Exr level = readExr(out.file("prefilter_" + std::to_string(m) + ".exr"));
            QCOMPARE(level.width, std::max(8, 4 * (32 >> m)));
            QCOMPARE(std::stod(level.roughness), m / 3.0);
            for (float v : level.rgb)
                QVERIFY(std::isfinite(v) && v >= 0.0f);
        }
        QVERIFY(!std::filesystem::exists(out.file("prefilter_4.exr")));

        const Exr lut = readExr(out.file("brdf_lut.exr"));
        QCOMPARE(lut.width, 128);
        // Top row is the roughest: top-right ~ (NdotV 1, r 1) = (0.3068, 0); bottom-right ~ (1, 0).
        const size_t topRight = size_t(127) * 3, bottomRight = (size_t(127) * 128 + 127) * 3;
        QVERIFY2(std::abs(lut.rgb[topRight] - 0.3068f) < 0.01f, qPrintable(QString::number(lut.rgb[topRight])));
        QVERIFY(std::abs(lut.rgb[bottomRight] - 1.0f) < 0.01f && lut.rgb[bottomRight + 1] < 0.01f);
        QCOMPARE(lut.rgb[bottomRight + 2], 0.0f);

        const std::string reportJson = readFileBytes(out.file("report.json"));
        QVERIFY(!reportJson.empty());
        const QJsonObject report = QJsonDocument::fromJson(QByteArray::fromStdString(reportJson)).object();
        const QJsonArray passes = report["passes"].toArray();
        QStringList names;
        for (const auto& p : passes) {
            const QJsonObject o = p.toObject();
            names << o["name"].toString();
            QVERIFY(o["gpuMs"].toDouble() >= 0.0);
            QVERIFY(o["samples"].toInteger() >= 1);
            QVERIFY(!o["resolution"].toString().isEmpty());
            QVERIFY2(o.contains("maxAbsError") && o.contains("rmsError"), qPrintable(o["name"].toString()));
        }
        QCOMPARE(names, QStringList({"environment", "irradiance", "prefilter_0", "prefilter_1", "prefilter_2",
                                     "prefilter_3", "brdf_lut"}));
    }

    void badInputExitsOneNamingTheFile()
    {
        TempDir out;
        const QString missing = QString::fromStdString(out.file("nope.hdr"));
        auto r = runLookbench({"bake", "--hdri", missing, "--out", QString::fromStdString(out.path())});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains(missing + ": file not found"), qPrintable(r.err));
        r = runLookbench({"bake", "--hdri", missing, "--out", QString::fromStdString(out.path()), "--cube-size", "100"});
        QCOMPARE(r.exitCode, 1);
        QVERIFY(r.err.contains("power of two"));
        r = runLookbench({"bake", "--out", QString::fromStdString(out.path())});
        QCOMPARE(r.exitCode, 1);
        QVERIFY(r.err.contains("--hdri"));
    }

    // No usable GL 4.5 core context (Mesa told to offer 3.3 only): exit 1 and say why.
    void noGl45ContextIsAClearError()
    {
        TempDir out;
        qputenv("MESA_GL_VERSION_OVERRIDE", "3.3");
        const auto r = runLookbench({"bake", "--hdri", QString::fromStdString(lookbench::test::resourcePath("hdri/studio.exr")),
                                     "--out", QString::fromStdString(out.path())});
        qunsetenv("MESA_GL_VERSION_OVERRIDE");
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("no usable OpenGL 4.5 core context"), qPrintable(r.err));
    }

    void reportWritesCsvAndPlot()
    {
        TempDir out;
        const auto r = runLookbench({"report", "--quick", "--hdri",
                                     QString::fromStdString(lookbench::test::resourcePath("hdri/studio.exr")), "--out",
                                     QString::fromStdString(out.path())});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        const std::string csv = readFileBytes(out.file("accuracy.csv"));
        QVERIFY(!csv.empty());
        const QStringList lines = QString::fromStdString(csv).split('\n', Qt::SkipEmptyParts);
        QCOMPARE(lines.first(), QString("pass,method,samples,ms,max_abs_error,rms_error,max_rel_error,default"));
        int defaults = 0;
        for (const QString& line : lines.mid(1)) {
            const QStringList f = line.split(',');
            QCOMPARE(f.size(), 8);
            QVERIFY(f[3].toDouble() >= 0.0 && f[4].toDouble() >= 0.0);
            defaults += f[7].toInt();
        }
        QCOMPARE(defaults, 3); // one default per pass: prefilter, irradiance, brdf_lut
        QVERIFY(QFile::exists(QString::fromStdString(out.file("accuracy.png"))));
    }
};

QTEST_GUILESS_MAIN(BakeCliTest)
#include "test_bake_cli.moc"
