// The preset library dock: thumbnails of every built-in preset rendered under the fixed rig on the
// panel's worker thread, cached by content hash and reloaded from the cache; the search field
// filters by name, id, category, description and tags; a click and a drop on the viewport apply the preset to the editor's document.
#include "editor/document/scene_document.h"
#include "editor/editor_main.h"
#include "editor/main_window.h"
#include "editor/panels/preset_library_panel.h"
#include "editor/viewport/viewport_widget.h"
#include "material/material_json.h"
#include "material/preset_library.h"
#include "support/editor/editor_fixture.h"
#include "support/test_support.h"

#include <QDockWidget>
#include <QDir>
#include <QFile>
#include <QLineEdit>
#include <QListWidget>
#include <QMimeData>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <map>

using namespace lookbench;
using namespace lookbench::editor;

namespace {
constexpr int kThumb = 48; // small: the panel's rendering is what is tested, not its resolution

std::map<QString, QString> presetNames(const std::vector<PresetEntry>& presets)
{
    std::map<QString, QString> names;
    for (const PresetEntry& p : presets) {
        std::string error;
        const auto doc = loadMaterial(p.jsonPath, &error);
        names[QString::fromStdString(p.id)] = doc ? QString::fromStdString(doc->material.name) : QString();
    }
    return names;
}

QColor at(const QImage& image, int x, int y)
{
    return image.pixelColor(x, y);
}

int colourDistance(const QColor& a, const QColor& b)
{
    return std::abs(a.red() - b.red()) + std::abs(a.green() - b.green()) + std::abs(a.blue() - b.blue());
}
} // namespace

class PresetLibraryPanelTest : public QObject {
    Q_OBJECT
    QTemporaryDir m_dir;
    std::vector<PresetEntry> m_presets;

    QString jsonOf(const char* id) const
    {
        for (const PresetEntry& p : m_presets)
            if (p.id == id)
                return QString::fromStdString(p.jsonPath.string());
        return {};
    }

private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true); // the main window's dock caches under ~/.qttest
        std::string error;
        m_presets = builtInPresets(&error);
        QVERIFY2(!m_presets.empty(), error.c_str());
    }

    void thumbnailsAreRenderedThenLoadedFromTheCache()
    {
        const QString cache = m_dir.filePath("cache");
        {
            PresetLibraryPanel panel(nullptr, m_presets, cache, kThumb);
            QSignalSpy finished(&panel, &PresetLibraryPanel::thumbnailsFinished);
            QSignalSpy messages(&panel, &PresetLibraryPanel::message);
            QVERIFY(panel.thumbnailsPending());
            QVERIFY(finished.wait(120000));
            QCOMPARE(messages.count(), 0);
            QCOMPARE(panel.thumbnailsRendered(), int(m_presets.size()));
            QCOMPARE(panel.thumbnailsFromCache(), 0);
            QImage background;
            for (const PresetEntry& p : m_presets) {
                const QString id = QString::fromStdString(p.id);
                const QImage image = panel.thumbnail(id);
                QCOMPARE(image.size(), QSize(kThumb, kThumb));
                // The rig's background in the corner, the same for all; the sphere differs from it.
                if (background.isNull())
                    background = image;
                QCOMPARE(at(image, 0, 0), at(background, 0, 0));
                QVERIFY2(colourDistance(at(image, kThumb / 2, kThumb / 2), at(image, 0, 0)) > 10, qPrintable(id));
                QVERIFY(!panel.itemFor(id)->icon().isNull());
                // The cache file holds exactly what is shown.
                const QString file = QDir(cache).filePath(PresetLibraryPanel::cacheFileName(QString::fromStdString(p.jsonPath.string()), kThumb));
                QCOMPARE(QImage(file).convertToFormat(QImage::Format_RGB888), image.convertToFormat(QImage::Format_RGB888));
            }
        }
        PresetLibraryPanel again(nullptr, m_presets, cache, kThumb);
        QVERIFY(!again.thumbnailsPending());
        QCOMPARE(again.thumbnailsFromCache(), int(m_presets.size()));
        QCOMPARE(again.thumbnailsRendered(), 0);
        QVERIFY(!again.thumbnail("gold").isNull());
    }

    void cacheKeyFollowsTheFileContentAndSize()
    {
        const QString gold = jsonOf("gold");
        QVERIFY(!gold.isEmpty());
        const QString copy = m_dir.filePath("copy.json");
        QVERIFY(QFile::copy(gold, copy));
        const QString key = PresetLibraryPanel::cacheFileName(gold, 96);
        QVERIFY(key.endsWith(".png") && key.size() == 40 + 4);
        QCOMPARE(PresetLibraryPanel::cacheFileName(copy, 96), key); // content, not path
        QVERIFY(PresetLibraryPanel::cacheFileName(gold, 64) != key);
        QFile f(copy);
        QVERIFY(f.open(QIODevice::Append));
        f.write(" ");
        f.close();
        QVERIFY(PresetLibraryPanel::cacheFileName(copy, 96) != key);
        QVERIFY(PresetLibraryPanel::cacheFileName(m_dir.filePath("absent.json"), 96).isEmpty());
    }

    void searchFiltersByNameCategoryDescriptionAndTags()
    {
        PresetLibraryPanel panel(nullptr, m_presets, m_dir.filePath("cache"), kThumb);
        // Everything a preset is searched by, read from its file independently of the panel.
        std::map<QString, QStringList> searched;
        for (const PresetEntry& p : m_presets) {
            std::string error;
            const auto doc = loadMaterial(p.jsonPath, &error);
            QVERIFY2(doc, error.c_str());
            const PresetMetadata m = presetMetadata(*doc);
            QStringList fields{QString::fromStdString(p.id), QString::fromStdString(doc->material.name),
                               QString::fromStdString(m.category), QString::fromStdString(m.description)};
            for (const std::string& tag : m.tags)
                fields << QString::fromStdString(tag);
            searched[QString::fromStdString(p.id)] = fields;
        }
        QCOMPARE(panel.visiblePresetIds().size(), int(m_presets.size()));

        QTest::keyClicks(panel.searchField(), "GOLD");
        QCOMPARE(panel.visiblePresetIds(), QStringList{"gold"});

        // "metal": names and the metal category; "mortar": a description only; "zzz": nothing.
        for (const QString needle : {"metal", "plastic", "mortar", "zzz"}) {
            panel.searchField()->clear();
            QTest::keyClicks(panel.searchField(), needle);
            QStringList expected;
            for (const auto& [id, fields] : searched)
                if (std::any_of(fields.begin(), fields.end(),
                                [&](const QString& f) { return f.contains(needle, Qt::CaseInsensitive); }))
                    expected << id;
            QCOMPARE(panel.visiblePresetIds(), expected);
            if (needle == "mortar") // the bricks' description: "Running-bond red brick with recessed mortar."
                QVERIFY(expected.contains("bricks"));
        }
        QVERIFY(panel.visiblePresetIds().isEmpty()); // "zzz"
        panel.setFilter("");
        QCOMPARE(panel.searchField()->text(), QString());
        QCOMPARE(panel.visiblePresetIds().size(), int(m_presets.size()));
    }

    void unreadablePresetIsReportedNamingItsFile()
    {
        const QString broken = m_dir.filePath("broken/broken.json");
        QVERIFY(test::writeTextFile(broken.toStdString(), "{\"schemaVersion\": 1, \"roughness\": "));
        PresetLibraryPanel panel(nullptr, {{"broken", broken.toStdString()}}, m_dir.filePath("cache2"), kThumb);
        QSignalSpy messages(&panel, &PresetLibraryPanel::message);
        QVERIFY(messages.wait(5000));
        QVERIFY2(messages.front().front().toString().contains("broken.json"), qPrintable(messages.front().front().toString()));
        QVERIFY(!(panel.itemFor("broken")->flags() & Qt::ItemIsEnabled));
        QVERIFY(!panel.thumbnailsPending());
    }

    void clickAndDropOnTheViewportApplyThePreset()
    {
        test::EditorFixture editor;
        QVERIFY(editor.show());
        MainWindow& window = *editor.window();
        auto* panel = window.findChild<PresetLibraryPanel*>();
        QVERIFY(panel);
        auto* dock = window.findChild<QDockWidget*>("presetDock");
        QVERIFY(dock);
        dock->raise();
        QTRY_VERIFY(panel->list()->isVisible());
        const auto names = presetNames(m_presets);

        // A click on the gold item.
        QListWidgetItem* gold = panel->itemFor("gold");
        QVERIFY(gold);
        panel->list()->scrollToItem(gold);
        const QRect rect = panel->list()->visualItemRect(gold);
        QVERIFY(!rect.isEmpty());
        QTest::mouseClick(panel->list()->viewport(), Qt::LeftButton, {}, rect.center());
        // Built-in presets are read-only: the document is an unsaved copy.
        QCOMPARE(QString::fromStdString(window.document()->scene().material.name), names.at("gold") + " (copy)");
        QVERIFY(window.document()->materialPath().isEmpty());

        // What a drag of the chrome item carries, as the list's model produces it for a real drag.
        QListWidgetItem* chrome = panel->itemFor("chrome");
        QVERIFY(chrome);
        std::unique_ptr<QMimeData> mime(panel->list()->model()->mimeData({panel->list()->indexFromItem(chrome)}));
        QVERIFY(mime && mime->hasUrls());
        QCOMPARE(mime->urls().front().toLocalFile().section('/', -1), QString("chrome.json"));

        // Dropped on the viewport: Qt hands the drag to the nearest ancestor accepting drops.
        ViewportWidget* view = window.viewport();
        const QPoint centre = view->rect().center();
        QDragEnterEvent enter(centre, Qt::CopyAction, mime.get(), Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(view, &enter);
        QVERIFY(enter.isAccepted());
        QDropEvent drop(QPointF(centre), Qt::CopyAction, mime.get(), Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(view, &drop);
        QVERIFY(drop.isAccepted());
        QCOMPARE(QString::fromStdString(window.document()->scene().material.name), names.at("chrome") + " (copy)");
        QVERIFY(!window.document()->isModified());
        QVERIFY(window.document()->materialPath().isEmpty());
    }
};

// The editor's GL 4.5 core format must be the default before QTEST_MAIN makes the application.
Q_CONSTRUCTOR_FUNCTION(configureSurfaceFormat)
QTEST_MAIN(PresetLibraryPanelTest)
#include "test_preset_library_panel.moc"
