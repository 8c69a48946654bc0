// The Debian package as a user gets it: made by CPack from this build tree, unpacked with
// `dpkg-deb -x` into a temporary root and run from there with no source tree to fall back on
// (LOOKBENCH_NO_SOURCE_FALLBACK=1, LOOKBENCH_DATA_DIR and OCIO unset, no display server).
//
// The install tree is staged with `cmake --install --strip` and handed to CPack as an installed
// directory: the same install rules and CPack settings as `cpack -G DEB`, but without its
// "preinstall" step, which would rebuild every out-of-date target of the build tree from inside a test.
// Paths come from packaging/CMakeLists.txt (LOOKBENCH_BUILD_DIR, LOOKBENCH_CMAKE_COMMAND, ...).
#include "support/test_support.h"

#include "image/hdr_image.h"

#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QProcessEnvironment>
#include <QRegularExpression>
#include <QTest>

namespace {

struct Run {
    int exitCode = -1;
    QString out;
    QString err;
    QString describe() const { return QString("exit %1\nstdout: %2\nstderr: %3").arg(exitCode).arg(out, err); }
};

Run runProgram(const QString& program, const QStringList& args,
               const QProcessEnvironment& env = QProcessEnvironment::systemEnvironment(),
               const QString& workDir = {})
{
    QProcess process;
    process.setProcessEnvironment(env);
    if (!workDir.isEmpty())
        process.setWorkingDirectory(workDir);
    process.start(program, args);
    Run result;
    if (!process.waitForStarted()) {
        result.err = "could not start " + program;
        return result;
    }
    if (!process.waitForFinished(300000)) {
        process.kill();
        process.waitForFinished();
        result.err = "timed out: " + program + " " + args.join(' ');
        return result;
    }
    result.exitCode = process.exitStatus() == QProcess::NormalExit ? process.exitCode() : -1;
    result.out = QString::fromUtf8(process.readAllStandardOutput());
    result.err = QString::fromUtf8(process.readAllStandardError());
    return result;
}

// Man pages escape '-' as '\-' so it prints as a hyphen, not a typographic dash.
QString roff(QString text)
{
    return text.replace("-", "\\-");
}

} // namespace

class PackageTest : public QObject {
    Q_OBJECT

    lookbench::test::TempDir m_temp;
    QString m_deb;
    QString m_root;   // where the package is unpacked
    QString m_prefix; // m_root + the packaging prefix (/usr)

    QString field(const QString& name) const
    {
        return runProgram("dpkg-deb", {"-f", m_deb, name}).out.trimmed();
    }

    // Runs the unpacked binary the way a user's shell would, minus anything that could point it
    // back at the build or source tree.
    Run runInstalled(const QStringList& args) const
    {
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.remove("LOOKBENCH_DATA_DIR");
        env.remove("OCIO");
        env.remove("DISPLAY");
        env.remove("WAYLAND_DISPLAY");
        env.insert("LOOKBENCH_NO_SOURCE_FALLBACK", "1");
        return runProgram(m_prefix + "/bin/lookbench", args, env, QString::fromStdString(m_temp.path()));
    }

    QString manPage() const
    {
        return runProgram("gzip", {"-dc", m_prefix + "/share/man/man1/lookbench.1.gz"}).out;
    }

    // Command names from `lookbench --help` ("Commands:" up to the blank line before "Options:").
    QStringList commands() const
    {
        const Run help = runInstalled({"--help"});
        QStringList names;
        bool inCommands = false;
        for (const QString& line : help.out.split('\n')) {
            if (line.startsWith("Commands:")) {
                inCommands = true;
                continue;
            }
            if (inCommands && line.trimmed().isEmpty())
                break;
            if (inCommands)
                names << line.trimmed().section(' ', 0, 0);
        }
        return names;
    }

private slots:
    void initTestCase()
    {
        const QString temp = QString::fromStdString(m_temp.path());
        const QString stage = temp + "/stage";
        const Run install = runProgram(LOOKBENCH_CMAKE_COMMAND, {"--install", LOOKBENCH_BUILD_DIR, "--strip",
                                                                 "--prefix", stage + LOOKBENCH_PACKAGING_PREFIX});
        QVERIFY2(install.exitCode == 0, qPrintable(install.describe()));

        const Run cpack = runProgram(LOOKBENCH_CPACK_COMMAND,
                                     {"-G", "DEB", "--config", LOOKBENCH_BUILD_DIR "/CPackConfig.cmake", "-B",
                                      temp + "/out", "-D", "CPACK_INSTALL_CMAKE_PROJECTS=", "-D",
                                      "CPACK_INSTALLED_DIRECTORIES=" + stage + ";."});
        QVERIFY2(cpack.exitCode == 0, qPrintable(cpack.describe()));

        const QString arch = runProgram("dpkg", {"--print-architecture"}).out.trimmed();
        QVERIFY(!arch.isEmpty());
        m_deb = temp + "/out/lookbench_" LOOKBENCH_VERSION "_" + arch + ".deb";
        QVERIFY2(QFileInfo::exists(m_deb), qPrintable("no " + m_deb + " after:\n" + cpack.out));

        m_root = temp + "/root";
        m_prefix = m_root + LOOKBENCH_PACKAGING_PREFIX;
        const Run unpack = runProgram("dpkg-deb", {"-x", m_deb, m_root});
        QVERIFY2(unpack.exitCode == 0, qPrintable(unpack.describe()));
    }

    void controlFieldsDescribeThePackage()
    {
        QCOMPARE(field("Package"), QStringLiteral("lookbench"));
        QCOMPARE(field("Version"), QStringLiteral(LOOKBENCH_VERSION));
        QCOMPARE(field("Section"), QStringLiteral("graphics"));
        QVERIFY2(field("Maintainer").contains(QRegularExpression("<[^@>]+@[^>]+>")), qPrintable(field("Maintainer")));
        const QString description = field("Description");
        QVERIFY2(description.contains("\n .\n"), qPrintable(description)); // a summary and two paragraphs
    }

    void dependsListsTheSharedLibraries()
    {
        const QString depends = field("Depends");
        // From dpkg-shlibdeps on the binary (Debian 12 package names, minus the soname version)...
        for (const char* package : {"libqt6core6", "libqt6gui6", "libqt6widgets6", "libqt6openglwidgets6",
                                    "libepoxy0", "libopenimageio", "libopencolorio", "libtinygltf", "libc6",
                                    "libstdc++6"})
            QVERIFY2(depends.contains(package), qPrintable(QString("%1 missing from Depends: %2").arg(package, depends)));
        // ...and the ones loaded with dlopen, listed by hand.
        for (const char* package : {"qt6-qpa-plugins", "libegl1", "libgl1-mesa-dri"})
            QVERIFY2(depends.contains(package), qPrintable(QString("%1 missing from Depends: %2").arg(package, depends)));
    }

    void treeHoldsBinaryDataAndDesktopIntegration()
    {
        for (const char* file : {"bin/lookbench", "share/lookbench/hdri/studio.exr",
                                 "share/applications/io.github.lookbench.Lookbench.desktop",
                                 "share/icons/hicolor/scalable/apps/lookbench.svg",
                                 "share/metainfo/io.github.lookbench.Lookbench.metainfo.xml",
                                 "share/man/man1/lookbench.1.gz", "share/doc/lookbench/changelog.gz",
                                 "share/lookbench/ocio/config.ocio",
                                 "share/lookbench/presets/gold/gold.json", "share/lookbench/presets/gold/albedo.png"})
            QVERIFY2(QFileInfo::exists(m_prefix + "/" + file), file);
        QVERIFY(QFileInfo(m_prefix + "/bin/lookbench").isExecutable());
        // Shaders are embedded in the binary; a shaders folder here would mean a stale install rule.
        QVERIFY(!QFileInfo::exists(m_prefix + "/share/lookbench/shaders"));
        // Presets ship as folders; the generator's flat input JSON would have no textures beside it.
        QVERIFY(!QFileInfo::exists(m_prefix + "/share/lookbench/presets/gold.json"));
    }

    void desktopAndMetainfoFilesValidate()
    {
        const Run desktop = runProgram("desktop-file-validate",
                                       {m_prefix + "/share/applications/io.github.lookbench.Lookbench.desktop"});
        QVERIFY2(desktop.exitCode == 0 && desktop.out.isEmpty(), qPrintable(desktop.describe()));
        const Run metainfo = runProgram("appstreamcli", {"validate", "--no-net",
                                        m_prefix + "/share/metainfo/io.github.lookbench.Lookbench.metainfo.xml"});
        QVERIFY2(metainfo.exitCode == 0, qPrintable(metainfo.describe()));
    }

    void versionMatchesThePackage()
    {
        const Run r = runInstalled({"--version"});
        QCOMPARE(r.exitCode, 0);
        QCOMPARE(r.out.trimmed(), "lookbench " + field("Version"));
    }

    void manPageCoversEveryCommandAndOption()
    {
        const QString man = manPage();
        QVERIFY2(man.contains(".TH LOOKBENCH 1") && man.contains("lookbench " LOOKBENCH_VERSION), qPrintable(man.left(400)));
        const QStringList names = commands();
        QVERIFY2(names.contains("gl-info"), qPrintable(names.join(',')));
        static const QRegularExpression longOption("--([a-z0-9][a-z0-9-]*)");
        for (const QString& name : names) {
            QVERIFY2(man.contains(".B " + roff(name)), qPrintable("the man page does not describe " + name));
            const Run help = runInstalled({name, "--help"});
            QVERIFY2(help.exitCode == 0, qPrintable(help.describe()));
            for (auto it = longOption.globalMatch(help.out); it.hasNext();) {
                const QString option = it.next().captured(1);
                if (option != "help")
                    QVERIFY2(man.contains("\\-\\-" + roff(option)),
                             qPrintable(QString("the man page does not describe %1 --%2").arg(name, option)));
            }
        }
    }

    void glInfoRunsFromTheUnpackedTree()
    {
        const Run r = runInstalled({"gl-info"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.describe()));
        QVERIFY2(r.out.contains("version:  4."), qPrintable(r.out));
    }

    void bakeRunsFromTheUnpackedTree()
    {
        // The installed studio HDRI, at a small size: this checks the packaged binary and data work,
        // the bake's accuracy has its own tests.
        const QString hdri = m_prefix + "/share/lookbench/hdri/studio.exr";
        const QString out = QString::fromStdString(m_temp.file("bake"));
        const Run r = runInstalled({"bake", "--hdri", hdri, "--out", out, "--cube-size", "32", "--samples", "16"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.describe()));

        const std::string reportJson = lookbench::test::readFileBytes((out + "/report.json").toStdString());
        QVERIFY2(!reportJson.empty(), qPrintable(out + "/report.json"));
        const QJsonObject report = QJsonDocument::fromJson(QByteArray::fromStdString(reportJson)).object();
        QCOMPARE(report.value("hdri").toString(), hdri);
        QStringList passes;
        for (const QJsonValue& pass : report.value("passes").toArray()) {
            const QJsonObject p = pass.toObject();
            passes << p.value("name").toString();
            if (p.contains("file"))
                QVERIFY2(QFileInfo::exists(out + "/" + p.value("file").toString()), qPrintable(p.value("file").toString()));
            // The BRDF LUT is computed at build time and embedded in the binary, so the packaged
            // (stripped) binary must still carry it: 4.4e-4 measured, 1e-2 leaves room for sample noise.
            if (p.value("name").toString() == "brdf_lut")
                QVERIFY2(p.value("maxAbsError").toDouble(-1) >= 0 && p.value("maxAbsError").toDouble() < 1e-2,
                         qPrintable(QString::number(p.value("maxAbsError").toDouble())));
        }
        // 32-pixel faces give log2(32) + 1 - 2 = 4 prefilter mips (down to 4x4).
        for (const char* name : {"environment", "irradiance", "prefilter_0", "prefilter_3", "brdf_lut"})
            QVERIFY2(passes.contains(name), qPrintable(passes.join(',')));
        for (const char* file : {"irradiance.exr", "prefilter_0.exr", "prefilter_3.exr", "brdf_lut.exr"})
            QVERIFY2(QFileInfo::exists(out + "/" + file), file);
    }

    // No --hdri: render lights with the default studio.exr found through the data-path search, so
    // this only passes if the unpacked share/lookbench is found. The installed gold preset (JSON and
    // generated textures) shades the sphere.
    void renderRunsFromTheUnpackedTree()
    {
        const QString exr = QString::fromStdString(m_temp.file("gold.exr"));
        const Run r = runInstalled({"render", "--out", exr, "--size", "64x48", "--samples", "1", "--material",
                                    m_prefix + "/share/lookbench/presets/gold/gold.json"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.describe()));
        QVERIFY2(r.out.contains("studio.exr"), qPrintable(r.out));

        std::string error;
        lookbench::HdrLoadReport report;
        const auto image = lookbench::loadHdri(exr.toStdString(), &report, &error);
        QVERIFY2(image, error.c_str());
        QCOMPARE(image->width, 64);
        QCOMPARE(image->height, 48);
        // The sphere fills the centre and faces the camera there, so Fresnel is close to gold's F0
        // (1, 0.766, 0.336): red must clearly exceed blue. The corner is the lit studio background.
        const glm::vec3 centre = image->pixels[size_t(24) * 64 + 32];
        const glm::vec3 corner = image->pixels[0];
        const QString values = QString("centre %1 %2 %3, corner %4 %5 %6").arg(centre.r).arg(centre.g).arg(centre.b)
                                   .arg(corner.r).arg(corner.g).arg(corner.b);
        QVERIFY2(centre.b > 0.0f && centre.r > 1.5f * centre.b, qPrintable(values));
        QVERIFY2(corner.r + corner.g + corner.b > 0.0f, qPrintable(values));
    }

    // `tonemap --display` with $OCIO unset reads Lookbench's own OCIO config through the data-path
    // search, so it shows which share/lookbench the unpacked binary uses. "Brighter" is a look only
    // that config defines.
    void tonemapReadsTheUnpackedOcioConfig()
    {
        const QString hdri = m_prefix + "/share/lookbench/hdri/studio.exr";
        const QString png = QString::fromStdString(m_temp.file("studio.png"));
        const Run r = runInstalled({"tonemap", hdri, png, "--display", "sRGB", "--look", "Brighter"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.describe()));
        QVERIFY2(r.out.contains("OCIO sRGB / Standard look Brighter"), qPrintable(r.out));
        QVERIFY2(QFileInfo(png).size() > 0, qPrintable(png));
    }

    // With the unpacked share/lookbench moved away nothing else may stand in for it: not the build
    // tree, not the source tree's resources/.
    void withoutItsShareFolderTheBinaryFindsNoData()
    {
        const QString share = m_prefix + "/share/lookbench";
        const QString moved = share + ".moved";
        QVERIFY(QDir().rename(share, moved));
        struct Restore {
            QString from, to;
            ~Restore() { QDir().rename(from, to); }
        } restore{moved, share};
        const Run r = runInstalled({"tonemap", moved + "/hdri/studio.exr",
                                    QString::fromStdString(m_temp.file("none.png")), "--display", "sRGB"});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("ocio/config.ocio not found in: " + share), qPrintable(r.err));
        QVERIFY2(!r.err.contains(LOOKBENCH_SOURCE_RESOURCES), qPrintable(r.err));
    }
};

QTEST_GUILESS_MAIN(PackageTest)
#include "test_package.moc"
