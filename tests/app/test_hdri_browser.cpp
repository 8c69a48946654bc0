// The HDRI browser dock under Xvfb: the shipped HDRIs, a chosen folder's files and the recent ones as
// thumbnails made off the UI thread and cached on disk; a click on a tile makes it the look's
// environment (one undo step: Ctrl+Z goes back); a file that cannot be read shows the broken tile
// with the reason in its tooltip.
#include "editor/document/scene_document.h"
#include "editor/editor_main.h"
#include "editor/hdri/hdri_thumbnail.h"
#include "editor/hdri/hdri_thumbnail_loader.h"
#include "editor/main_window.h"
#include "editor/panels/environment_panel.h"
#include "editor/panels/hdri_browser_panel.h"
#include "editor/viewport/environment_loader.h"
#include "support/editor/editor_fixture.h"
#include "support/test_support.h"

#include <OpenImageIO/typedesc.h>

#include <QDir>
#include <QDockWidget>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QSettings>
#include <QStandardPaths>
#include <QTest>
#include <QUndoStack>

#include <algorithm>
#include <cmath>

using namespace lookbench;
using namespace lookbench::editor;

namespace {

// Spread of an image's grey values (0 for a uniform image).
int valueRange(const QImage& image)
{
    int lo = 255, hi = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) {
            const int v = qGray(image.pixel(x, y));
            lo = std::min(lo, v);
            hi = std::max(hi, v);
        }
    return hi - lo;
}

// A small lat-long sky: bright at the top, a warm sun spot, dark below the horizon.
bool writeSky(const QString& path, int width, float sunX)
{
    const int height = width / 2;
    std::vector<float> px(size_t(width) * size_t(height) * 3);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const float up = 1.0f - float(y) / float(height);
            const float sun = std::exp(-40.0f * std::pow(float(x) / float(width) - sunX, 2.0f));
            float* p = &px[(size_t(y) * size_t(width) + size_t(x)) * 3];
            p[0] = 0.05f + up * 2.0f + 8.0f * sun;
            p[1] = 0.05f + up * 2.5f + 5.0f * sun;
            p[2] = 0.05f + up * 4.0f;
        }
    return test::writeImageFile(path.toStdString(), width, height, 3, OIIO::TypeDesc::FLOAT, px);
}

} // namespace

class HdriBrowserTest : public QObject {
    Q_OBJECT
    test::EditorFixture m_editor;
    MainWindow* window() { return m_editor.window(); }
    SceneDocument* doc() { return m_editor.document(); }
    HdriBrowserPanel* browser() { return window()->hdriBrowser(); }
    QString folder() { return m_editor.filePath("hdris"); }
    QString cache() { return m_editor.filePath("thumbnail-cache"); }

private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true); // the window's thumbnail cache is not the user's
        QVERIFY(QDir().mkpath(folder()));
        QVERIFY(writeSky(folder() + "/a_sky.hdr", 64, 0.3f));
        QVERIFY(writeSky(folder() + "/b_sky.exr", 96, 0.7f));
        QVERIFY(test::writeTextFile((folder() + "/notes.txt").toStdString(), "not an HDRI"));
        // A Radiance header with nothing readable after it.
        QVERIFY(test::writeTextFile((folder() + "/broken.hdr").toStdString(),
                                    "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 64 +X 128\n\x01\x02garbage"));
        QVERIFY(m_editor.open(QSize(1400, 900)));
    }

    void theDockIsInTheViewMenuAndReachedFromTheEnvironmentPanel()
    {
        QDockWidget* dock = window()->hdriBrowserDock();
        QVERIFY(dock && window()->docks().contains(dock));
        QVERIFY(dock->toggleViewAction()->text().contains("HDRI"));
        dock->hide();
        auto* browse = window()->environmentPanel()->findChild<QPushButton*>("browseHdris");
        QVERIFY(browse);
        QTest::mouseClick(browse, Qt::LeftButton);
        QVERIFY(dock->isVisible());
    }

    void builtInsAreListedWithThumbnails()
    {
        const QStringList builtIns = builtInHdris();
        QCOMPARE(builtIns.size(), 3);
        QCOMPARE(browser()->listedPaths(HdriBrowserPanel::BuiltIn), builtIns);
        QTRY_VERIFY_WITH_TIMEOUT(!browser()->thumbnailsPending(), 120000);
        for (const QString& path : builtIns) {
            const QImage t = browser()->thumbnail(path);
            QVERIFY2(!browser()->isBroken(path), qPrintable(path));
            QCOMPARE(t.size(), QSize(HdriBrowserPanel::kThumbnailWidth, HdriBrowserPanel::kThumbnailWidth / 2));
            const int range = valueRange(t);
            qInfo("%s: thumbnail grey range %d code values", qPrintable(QFileInfo(path).fileName()), range);
            QVERIFY2(range > 20, qPrintable(QString::number(range)));
        }
        // Different skies give different thumbnails.
        QVERIFY(browser()->thumbnail(builtIns[0]) != browser()->thumbnail(builtIns[1]));
        // The environment in use (the default, studio) is the highlighted tile.
        QCOMPARE(browser()->currentPath(), defaultHdriPath());
    }

    void choosingAFolderListsItsHdrisAndRemembersIt()
    {
        browser()->setFolder(folder());
        const QStringList listed = browser()->listedPaths(HdriBrowserPanel::Folder);
        const QStringList expected{folder() + "/a_sky.hdr", folder() + "/b_sky.exr", folder() + "/broken.hdr"};
        QCOMPARE(listed, expected);
        QCOMPARE(m_editor.settings()->value("hdriBrowser/folder").toString(), folder());
        QTRY_VERIFY_WITH_TIMEOUT(!browser()->thumbnailsPending(), 60000);
        QVERIFY(valueRange(browser()->thumbnail(expected[0])) > 20);
        QVERIFY(valueRange(browser()->thumbnail(expected[1])) > 20);

        // Search by name, and the group filter.
        browser()->setFilter("SKY");
        QCOMPARE(browser()->visiblePaths(), (QStringList{expected[0], expected[1]}));
        browser()->setFilter("");
        browser()->setShownGroups(HdriBrowserPanel::BuiltIn);
        QCOMPARE(browser()->visiblePaths(), builtInHdris());
        browser()->setShownGroups(HdriBrowserPanel::BuiltIn | HdriBrowserPanel::Recent | HdriBrowserPanel::Folder);
        QCOMPARE(browser()->visiblePaths().size(), 6);

        // A new panel on the same settings lists the same folder.
        HdriBrowserPanel again(doc(), *m_editor.settings(), cache());
        QCOMPARE(again.folder(), folder());
        QCOMPARE(again.listedPaths(HdriBrowserPanel::Folder), expected);
        QTRY_VERIFY_WITH_TIMEOUT(!again.thumbnailsPending(), 60000);
    }

    void aCorruptFileShowsTheBrokenTileAndWhy()
    {
        browser()->setFolder(folder());
        QTRY_VERIFY_WITH_TIMEOUT(!browser()->thumbnailsPending(), 60000);
        const QString broken = folder() + "/broken.hdr";
        QVERIFY(browser()->isBroken(broken));
        QCOMPARE(browser()->thumbnail(broken), hdriBrokenImage(HdriBrowserPanel::kThumbnailWidth));
        const QString tip = browser()->itemFor(broken)->toolTip();
        qInfo("broken tile's tooltip: %s", qPrintable(tip));
        QVERIFY2(tip.contains("broken.hdr") && tip.count("broken.hdr") >= 2, qPrintable(tip)); // name, and the reason's file
        QVERIFY(!browser()->isBroken(folder() + "/a_sky.hdr"));
    }

    void clickingATileChangesTheEnvironmentAndCtrlZGoesBack()
    {
        browser()->setFolder(folder());
        window()->hdriBrowserDock()->show();
        window()->hdriBrowserDock()->raise();
        QListWidget* list = browser()->list();
        const QString sky = folder() + "/b_sky.exr";
        QListWidgetItem* item = browser()->itemFor(sky);
        QVERIFY(item);
        list->scrollToItem(item);
        const int steps = doc()->undoStack()->count();
        QTest::mouseClick(list->viewport(), Qt::LeftButton, Qt::NoModifier, list->visualItemRect(item).center());
        QCOMPARE(QString::fromStdString(doc()->scene().environment.hdriPath), sky);
        QCOMPARE(doc()->undoStack()->count(), steps + 1);
        QCOMPARE(browser()->currentPath(), sky);
        QVERIFY(m_editor.waitForEnvironment());
        // Once it has loaded it is a recent HDRI too.
        QTRY_VERIFY(browser()->listedPaths(HdriBrowserPanel::Recent).contains(sky));

        window()->activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(window()));
        list->setFocus();
        QTest::keyClick(list, Qt::Key_Z, Qt::ControlModifier);
        QCOMPARE(QString::fromStdString(doc()->scene().environment.hdriPath), QString()); // the default again
        QCOMPARE(browser()->currentPath(), defaultHdriPath());
        QVERIFY(m_editor.waitForEnvironment());
    }

    void thumbnailsAreCachedByPathTimeAndSize()
    {
        const QString local = m_editor.filePath("cached");
        QVERIFY(QDir().mkpath(local));
        QVERIFY(writeSky(local + "/one.hdr", 64, 0.5f));
        QVERIFY(writeSky(local + "/two.hdr", 64, 0.2f));
        QSettings settings(m_editor.filePath("cache-test.ini"), QSettings::IniFormat);
        settings.setValue("hdriBrowser/folder", local);
        const int listed = int(builtInHdris().size()) + 2;
        {
            HdriBrowserPanel first(doc(), settings, cache() + "-own");
            QTRY_VERIFY_WITH_TIMEOUT(!first.thumbnailsPending(), 120000);
            QCOMPARE(first.loader()->made(), listed);
        }
        HdriBrowserPanel second(doc(), settings, cache() + "-own");
        QTRY_VERIFY_WITH_TIMEOUT(!second.thumbnailsPending(), 60000);
        QCOMPARE(second.loader()->fromCache(), listed);
        QCOMPARE(second.loader()->made(), 0);
        const QImage before = second.thumbnail(local + "/one.hdr");

        // The same name with other pixels (and size) is made again, not taken from the cache.
        QVERIFY(writeSky(local + "/one.hdr", 128, 0.9f));
        HdriBrowserPanel third(doc(), settings, cache() + "-own");
        QTRY_VERIFY_WITH_TIMEOUT(!third.thumbnailsPending(), 60000);
        QCOMPARE(third.loader()->made(), 1);
        QVERIFY(third.thumbnail(local + "/one.hdr") != before);
    }

    void aFolderOfTwoHundredFilesListsAtOnceAndFillsInProgressively()
    {
        const QString big = m_editor.filePath("many");
        QVERIFY(QDir().mkpath(big));
        for (int i = 0; i < 200; ++i)
            QVERIFY(writeSky(big + QString("/sky_%1.hdr").arg(i, 3, 10, QChar('0')), 32, float(i) / 200.0f));
        QSettings settings(m_editor.filePath("many.ini"), QSettings::IniFormat);
        HdriBrowserPanel panel(doc(), settings, cache() + "-many");
        QTRY_VERIFY_WITH_TIMEOUT(!panel.thumbnailsPending(), 60000);
        int delivered = 0;
        connect(panel.loader(), &HdriThumbnailLoader::loaded, this, [&delivered] { ++delivered; });
        panel.setFolder(big);
        // Every tile is there at once, each still waiting for its thumbnail: none was made on this thread.
        QCOMPARE(panel.listedPaths(HdriBrowserPanel::Folder).size(), 200);
        QCOMPARE(delivered, 0);
        QVERIFY(panel.thumbnailsPending());
        QTRY_VERIFY_WITH_TIMEOUT(!panel.thumbnailsPending(), 300000);
        QCOMPARE(delivered, 200);
        for (const QString& path : panel.listedPaths(HdriBrowserPanel::Folder))
            QVERIFY2(!panel.isBroken(path) && !panel.thumbnail(path).isNull(), qPrintable(path));
    }

    void cleanupTestCase()
    {
        // Thumbnails still being made for the window's panel are waited for by its loader.
        m_editor.closeWindow();
    }
};

// The editor's GL 4.5 core format must be the default before QTEST_MAIN makes the application.
Q_CONSTRUCTOR_FUNCTION(configureSurfaceFormat)
QTEST_MAIN(HdriBrowserTest)
#include "test_hdri_browser.moc"
