// The user preset library (issue 18): File > Save as preset writes material.json, its textures and a
// thumbnail into <AppDataLocation>/presets/<name>/; the Presets dock shows it first with a USER
// badge; it can be renamed and deleted (after a confirmation); applying it opens it as the
// document, which may be saved; built-ins stay byte for byte what they were. Search covers name,
// category, description and tags; the tooltip is the description; no name is cut.
#include "editor/document/scene_document.h"
#include "editor/editor_main.h"
#include "editor/main_window.h"
#include "editor/panels/preset_library_panel.h"
#include "editor/presets/preset_tile.h"
#include "editor/presets/user_preset_library.h"
#include "material/material_json.h"
#include "material/preset_library.h"
#include "support/editor/editor_fixture.h"
#include "support/test_support.h"

#include <QDateTime>
#include <QDir>
#include <QDockWidget>
#include <QFile>
#include <QFileInfo>
#include <QIcon>
#include <QLineEdit>
#include <QListWidget>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QStyleOptionViewItem>
#include <QStyledItemDelegate>
#include <QTemporaryDir>
#include <QTest>

#include <map>

using namespace lookbench;
using namespace lookbench::editor;

namespace {
constexpr const char* kLongName = "Brushed copper, hand polished, warm studio variant";

// Bytes of every file under `folder` (relative path -> bytes).
std::map<QString, std::string> folderBytes(const QString& folder)
{
    std::map<QString, std::string> out;
    const QDir root(folder);
    for (const QFileInfo& f : QDir(folder).entryInfoList(QDir::Files | QDir::NoDotAndDotDot))
        out[root.relativeFilePath(f.filePath())] = test::readFileBytes(f.filePath().toStdString());
    return out;
}

bool waitForThumbnails(PresetLibraryPanel* panel)
{
    return QTest::qWaitFor([&] { return !panel->thumbnailsPending(); }, 300000);
}
} // namespace

class UserPresetsTest : public QObject {
    Q_OBJECT
    QTemporaryDir m_home; // QStandardPaths' test mode puts AppDataLocation under $HOME/.qttest
    std::unique_ptr<test::EditorFixture> m_editor;
    QString m_bricks;               // the built-in's JSON
    std::map<QString, std::string> m_bricksBytes; // its folder, before anything ran

    MainWindow* window() { return m_editor->window(); }
    SceneDocument* doc() { return m_editor->document(); }
    PresetLibraryPanel* panel() { return window()->presetLibraryPanel(); }
    QString userRoot() const { return UserPresetLibrary::defaultFolder(); }

    QString saveLongPreset()
    {
        QString error;
        PresetMetadata metadata;
        metadata.description = "Zebrawood-like warm copper, polished by hand.";
        metadata.category = "metal";
        metadata.tags = {"warm", "anisotropic-look"};
        if (!window()->saveAsPreset(kLongName, metadata, &error))
            qWarning("%s", qPrintable(error));
        return panel()->userPresetId(QDir(userRoot()).filePath(UserPresetLibrary::safeFolderName(kLongName) + "/material.json"));
    }

private slots:
    void initTestCase()
    {
        QVERIFY(m_home.isValid());
        qputenv("HOME", m_home.path().toLocal8Bit());
        QStandardPaths::setTestModeEnabled(true);
        QVERIFY2(userRoot().startsWith(m_home.path()), qPrintable(userRoot()));
        m_bricks = QString::fromStdString(test::builtInPresetJson("bricks"));
        QVERIFY(!m_bricks.isEmpty());
        m_bricksBytes = folderBytes(QFileInfo(m_bricks).absolutePath());
        QVERIFY(m_bricksBytes.size() >= 5); // the JSON and its four maps
        m_editor = std::make_unique<test::EditorFixture>();
        QVERIFY(m_editor->show());
        QVERIFY(panel() && panel()->userLibrary());
        QVERIFY(waitForThumbnails(panel())); // the built-ins' thumbnails, rendered once into the temporary cache
    }

    void cleanupTestCase()
    {
        m_editor.reset();
        // Whatever the tests did, the built-in preset folder is what it was, byte for byte.
        QVERIFY(folderBytes(QFileInfo(m_bricks).absolutePath()) == m_bricksBytes);
    }

    void saveAsPresetWritesMaterialTexturesAndThumbnail()
    {
        QString error;
        QVERIFY2(window()->openMaterial(m_bricks, &error), qPrintable(error)); // a copy: textured
        doc()->edit("Roughness", [](SceneDescription& s) { s.material.roughness = 0.35f; });
        const QString id = saveLongPreset();
        QVERIFY2(!id.isEmpty(), "the saved preset is not in the dock");
        const QString json = panel()->jsonPathOf(id);
        QCOMPARE(QFileInfo(json).absolutePath(),
                 QDir(userRoot()).filePath("brushed_copper_hand_polished_warm_studio_variant"));
        // The material, its metadata and its own copies of the textures, byte for byte.
        std::string message;
        const auto saved = loadMaterial(json.toStdString(), &message);
        QVERIFY2(saved && saved->missingTextures.empty(), message.c_str());
        QCOMPARE(QString::fromStdString(saved->material.name), QString(kLongName));
        QCOMPARE(saved->material.roughness, 0.35f);
        const PresetMetadata metadata = presetMetadata(*saved);
        QCOMPARE(metadata.category, std::string("metal"));
        QVERIFY((metadata.tags == std::vector<std::string>{"warm", "anisotropic-look"}));
        const QString albedo = QString::fromStdString(saved->material.texture(TextureSlot::BaseColor).path);
        QVERIFY2(albedo.startsWith(QFileInfo(json).absolutePath() + "/textures/"), qPrintable(albedo));
        QVERIFY(test::readFileBytes(albedo.toStdString()) == m_bricksBytes.at("albedo.png"));
        // The open document is still the unsaved copy of the built-in.
        QVERIFY(doc()->materialPath().isEmpty());

        // In the dock: first, badged, its thumbnail rendered and written beside it.
        QVERIFY(panel()->isUserPreset(id));
        QCOMPARE(panel()->list()->item(0)->data(Qt::UserRole).toString(), id);
        QVERIFY(!panel()->isUserPreset("bricks"));
        QVERIFY(waitForThumbnails(panel()));
        const QImage thumbnail = panel()->thumbnail(id);
        QCOMPARE(thumbnail.size(), QSize(96, 96));
        const QImage written(UserPresetLibrary::thumbnailPath(json));
        QCOMPARE(written.convertToFormat(QImage::Format_RGB888), thumbnail.convertToFormat(QImage::Format_RGB888));
        // The sphere in the middle differs from the rig's background in the corner.
        const QColor centre = thumbnail.pixelColor(48, 48), corner = thumbnail.pixelColor(90, 90);
        QVERIFY(std::abs(centre.red() - corner.red()) + std::abs(centre.green() - corner.green()) > 10);
        // The badge: the icon's top-left corner is the badge's blue, not the thumbnail.
        const QImage icon = panel()->list()->item(0)->icon().pixmap(96, 96).toImage();
        QCOMPARE(icon.pixelColor(4, 8), QColor(40, 110, 200));
        QVERIFY(thumbnail.pixelColor(4, 8) != QColor(40, 110, 200));
        // The tooltip is the description (and the whole name), never a path.
        const QString tip = panel()->list()->item(0)->toolTip();
        QVERIFY2(tip.contains("Zebrawood-like warm copper") && tip.contains(kLongName) && !tip.contains(userRoot()),
                 qPrintable(tip));
    }

    void searchMatchesCategoryDescriptionAndTags()
    {
        const QString id = panel()->userPresetId(
            QDir(userRoot()).filePath("brushed_copper_hand_polished_warm_studio_variant/material.json"));
        QVERIFY(!id.isEmpty());
        panel()->setFilter("zebrawood"); // description only
        QCOMPARE(panel()->visiblePresetIds(), QStringList{id});
        panel()->setFilter("ANISOTROPIC-LOOK"); // a tag
        QCOMPARE(panel()->visiblePresetIds(), QStringList{id});
        panel()->setFilter("running-bond"); // the built-in bricks' description
        QCOMPARE(panel()->visiblePresetIds(), QStringList{"bricks"});
        panel()->setFilter("stone"); // a category: bricks and cobblestone at least, not the copper
        QVERIFY(panel()->visiblePresetIds().contains("bricks"));
        QVERIFY(!panel()->visiblePresetIds().contains(id));
        panel()->setFilter("");
        // The built-ins' tooltips are their descriptions too.
        const QString tip = panel()->itemFor("bricks")->toolTip();
        QVERIFY2(tip.contains("Running-bond red brick with recessed mortar.") && !tip.contains(".json"), qPrintable(tip));
    }

    void namesAreShownWhole()
    {
        QListWidget* list = panel()->list();
        window()->findChild<QDockWidget*>("presetDock")->raise();
        QTRY_VERIFY(list->isVisible());
        const QSize grid = list->gridSize();
        for (int row = 0; row < list->count(); ++row) {
            QListWidgetItem* item = list->item(row);
            // What the view asks of its delegate: the name wrapped in the cell's width must fit the cell.
            QStyleOptionViewItem option;
            option.initFrom(list->viewport());
            option.font = list->font();
            option.decorationSize = list->iconSize();
            option.decorationPosition = QStyleOptionViewItem::Top;
            option.decorationAlignment = Qt::AlignCenter;
            option.displayAlignment = Qt::AlignHCenter | Qt::AlignTop;
            option.features = QStyleOptionViewItem::WrapText | QStyleOptionViewItem::HasDisplay |
                              QStyleOptionViewItem::HasDecoration;
            const QRect shown = list->visualItemRect(item); // where the view paints it
            QVERIFY(grid.width() >= shown.width() && grid.height() >= shown.height());
            // The name laid out as the delegate paints it, wrapped in the painted width, must fit in it.
            option.rect = QRect(QPoint(), QSize(shown.width(), grid.height()));
            option.textElideMode = Qt::ElideNone;
            const QSize needs = list->itemDelegate()->sizeHint(option, list->indexFromItem(item));
            QVERIFY2(needs.width() <= shown.width() && needs.height() <= shown.height(),
                     qPrintable(QString("%1: needs %2x%3, painted in %4x%5").arg(item->text()).arg(needs.width())
                                    .arg(needs.height()).arg(shown.width()).arg(shown.height())));
            // And the lines of the name each fit the width the cell wraps them in.
            const QFontMetrics fm(list->font());
            for (const QString& word : item->text().split(' '))
                QVERIFY2(fm.horizontalAdvance(word) <= presetTextWidth(grid), qPrintable(word));
        }
        QVERIFY(panel()->itemFor("brushed_metal"));
        QCOMPARE(panel()->itemFor("brushed_metal")->text(), QString("Brushed aluminium"));
    }

    void applyingAUserPresetOpensItAndSavingWritesIt()
    {
        const QString json = QDir(userRoot()).filePath("brushed_copper_hand_polished_warm_studio_variant/material.json");
        const QString id = panel()->userPresetId(json);
        QVERIFY(!id.isEmpty());
        panel()->applyPreset(id);
        // The user's own file: the document itself, not a copy.
        QCOMPARE(doc()->materialPath(), QFileInfo(json).absoluteFilePath());
        QCOMPARE(QString::fromStdString(doc()->scene().material.name), QString(kLongName));
        const QDateTime thumbnailTime = QFileInfo(UserPresetLibrary::thumbnailPath(json)).lastModified();
        QTest::qWait(20); // file times have to differ
        doc()->edit("Roughness", [](SceneDescription& s) { s.material.roughness = 0.8f; });
        QString error;
        QVERIFY2(window()->saveMaterial(&error), qPrintable(error));
        std::string message;
        const auto saved = loadMaterial(json.toStdString(), &message);
        QVERIFY2(saved, message.c_str());
        QCOMPARE(saved->material.roughness, 0.8f);
        QCOMPARE(presetMetadata(*saved).description, std::string("Zebrawood-like warm copper, polished by hand."));
        // Its tile follows: the thumbnail is rendered again for the saved material.
        QVERIFY(waitForThumbnails(panel()));
        QVERIFY(QFileInfo(UserPresetLibrary::thumbnailPath(json)).lastModified() > thumbnailTime);
    }

    void renameChangesNameAndFolder()
    {
        const QString json = QDir(userRoot()).filePath("brushed_copper_hand_polished_warm_studio_variant/material.json");
        const QString id = panel()->userPresetId(json);
        QVERIFY(!id.isEmpty());
        QSignalSpy renamed(panel(), &PresetLibraryPanel::userPresetRenamed);
        QString error;
        QVERIFY2(panel()->renameUserPreset(id, "Copper, satin", &error), qPrintable(error));
        QCOMPARE(renamed.count(), 1);
        const QString moved = QDir(userRoot()).filePath("copper_satin/material.json");
        QVERIFY(!QFileInfo::exists(QFileInfo(json).absolutePath()));
        QVERIFY(QFileInfo(moved).isFile());
        QVERIFY(QFileInfo(QDir(userRoot()).filePath("copper_satin/textures/baseColor.png")).isFile());
        std::string message;
        const auto loaded = loadMaterial(moved.toStdString(), &message);
        QVERIFY2(loaded && loaded->missingTextures.empty(), message.c_str());
        QCOMPARE(QString::fromStdString(loaded->material.name), QString("Copper, satin"));
        QCOMPARE(loaded->material.roughness, 0.8f);
        const QString newId = panel()->userPresetId(moved);
        QVERIFY(!newId.isEmpty() && panel()->itemFor(newId));
        QCOMPARE(panel()->itemFor(newId)->text(), QString("Copper, satin"));
        QVERIFY(!panel()->itemFor(id));
        // It was the open document: the document follows it.
        QCOMPARE(doc()->materialPath(), QFileInfo(moved).absoluteFilePath());
        QCOMPARE(QString::fromStdString(doc()->scene().material.name), QString("Copper, satin"));
        // A built-in cannot be renamed.
        QVERIFY(!panel()->renameUserPreset("bricks", "Mine", &error));
        QVERIFY2(error.contains("read-only"), qPrintable(error));
    }

    void deleteAsksFirst()
    {
        const QString json = QDir(userRoot()).filePath("copper_satin/material.json");
        const QString id = panel()->userPresetId(json);
        QVERIFY(!id.isEmpty());
        QStringList questions;
        bool answer = false;
        panel()->setConfirm([&](const QString& q) {
            questions << q;
            return answer;
        });
        QVERIFY(!panel()->deleteUserPreset(id));
        QCOMPARE(questions.size(), 1);
        QVERIFY2(questions.front().contains("Copper, satin"), qPrintable(questions.front()));
        QVERIFY(QFileInfo(json).isFile()); // "no": nothing happened
        answer = true;
        QString error;
        QVERIFY2(panel()->deleteUserPreset(id, &error), qPrintable(error));
        QVERIFY(!QFileInfo::exists(QFileInfo(json).absolutePath()));
        QVERIFY(!panel()->itemFor(id));
        QVERIFY(QDir(userRoot()).entryList(QDir::AllEntries | QDir::NoDotAndDotDot | QDir::Hidden).isEmpty());
        // The open document was that preset: it is an unsaved material now, its textures kept elsewhere.
        QVERIFY(doc()->materialPath().isEmpty());
        QCOMPARE(QString::fromStdString(doc()->scene().material.name), QString("Copper, satin"));
        const std::string kept = doc()->scene().material.texture(TextureSlot::BaseColor).path;
        QVERIFY2(!QString::fromStdString(kept).startsWith(userRoot()), kept.c_str());
        QVERIFY(test::readFileBytes(kept) == m_bricksBytes.at("albedo.png"));
        QVERIFY(!panel()->deleteUserPreset("bricks", &error));
        QVERIFY(QFileInfo(m_bricks).isFile());
    }

    void builtInStaysUnchangedAfterApplyEditAndSave()
    {
        panel()->applyPreset("bricks");
        QVERIFY(doc()->materialPath().isEmpty()); // a copy
        doc()->edit("Roughness", [](SceneDescription& s) { s.material.roughness = 0.1f; });
        QString error;
        QVERIFY(!window()->saveMaterialAs(m_bricks, &error));
        QVERIFY(!window()->saveMaterialAs(QFileInfo(m_bricks).absolutePath() + "/other.json", &error));
        QVERIFY(window()->saveAsPreset("Bricks, smooth", {}, &error));
        QVERIFY(folderBytes(QFileInfo(m_bricks).absolutePath()) == m_bricksBytes);
        QVERIFY(QFileInfo(QDir(userRoot()).filePath("bricks_smooth/material.json")).isFile());
        QVERIFY(waitForThumbnails(panel()));
    }

    void hostileCasesStayInsideTheLibrary()
    {
        const QDir root(userRoot());
        const QStringList before = root.entryList(QDir::AllEntries | QDir::NoDotAndDotDot | QDir::Hidden);
        // A name that is a path lands in one folder inside the library.
        QString error;
        QVERIFY2(window()->saveAsPreset("../../etc", {}, &error), qPrintable(error));
        QVERIFY(QFileInfo(root.filePath("etc/material.json")).isFile());
        QVERIFY(!QFileInfo::exists(QFileInfo(root.absolutePath()).absolutePath() + "/etc"));
        // A texture that cannot be read: refused, naming the slot, and nothing is left behind.
        doc()->edit("Base colour map", [](SceneDescription& s) {
            s.material.texture(TextureSlot::BaseColor).path = "/nonexistent/albedo.png";
        });
        QVERIFY(!window()->saveAsPreset("Broken maps", {}, &error));
        QVERIFY2(error.contains("textures.baseColor") && error.contains("/nonexistent/albedo.png"), qPrintable(error));
        QCOMPARE(root.entryList(QDir::AllEntries | QDir::NoDotAndDotDot | QDir::Hidden), QStringList(before) << "etc");
        // A preset folder that is a link to elsewhere: deleting it removes the link, not what it points at.
        QTemporaryDir elsewhere;
        const QString outside = elsewhere.filePath("linked/material.json");
        QVERIFY(test::writeTextFile(outside.toStdString(), "{\"schemaVersion\": 1, \"name\": \"Linked\"}"));
        QVERIFY(QFile::link(elsewhere.filePath("linked"), root.filePath("linked")));
        panel()->reloadUserPresets();
        const QString id = panel()->userPresetId(root.filePath("linked/material.json"));
        QVERIFY(!id.isEmpty());
        panel()->setConfirm([](const QString&) { return true; });
        QVERIFY2(panel()->deleteUserPreset(id, &error), qPrintable(error));
        QVERIFY(!QFileInfo::exists(root.filePath("linked")));
        QVERIFY(QFileInfo(outside).isFile());
        QVERIFY(waitForThumbnails(panel()));
    }
};

// The editor's GL 4.5 core format must be the default before QTEST_MAIN makes the application.
Q_CONSTRUCTOR_FUNCTION(configureSurfaceFormat)
QTEST_MAIN(UserPresetsTest)
#include "test_user_presets.moc"
