#pragma once
// HDRI browser dock: the shipped HDRIs, the recent ones and those of a chosen folder (.hdr, .exr; the
// folder is remembered in the settings) as a grid of lat-long thumbnails, with a search by name and a
// choice of which group to show. A click makes that HDRI the look's environment, one undo step as
// choosing it from the Environment panel's list is; the environment in use is highlighted.
// Thumbnails come from editor/hdri/hdri_thumbnail_loader.h, off the UI thread, one by one; a file
// that cannot be read gets the broken tile and the reason in its tooltip.

#include <QDateTime>
#include <QHash>
#include <QImage>
#include <QSet>
#include <QString>
#include <QStringList>
#include <QWidget>

class QComboBox;
class QLabel;
class QLineEdit;
class QListWidget;
class QListWidgetItem;
class QPushButton;
class QSettings;

namespace lookbench::editor {

class HdriThumbnailLoader;
class SceneDocument;

class HdriBrowserPanel : public QWidget {
    Q_OBJECT
public:
    // Groups an HDRI is listed in (one file may be in several).
    enum Group { BuiltIn = 1, Recent = 2, Folder = 4 };
    static constexpr int kThumbnailWidth = 128;

    // `settings`: the recent HDRIs ("hdris" RecentFiles) and the folder ("hdriBrowser/folder").
    // `cacheFolder`: where thumbnails are kept between runs (default: defaultCacheFolder()).
    HdriBrowserPanel(SceneDocument* document, QSettings& settings, QString cacheFolder = defaultCacheFolder(),
                     QWidget* parent = nullptr);
    ~HdriBrowserPanel() override;

    static QString defaultCacheFolder(); // <QStandardPaths::CacheLocation>/hdri-thumbnails
    // The .hdr and .exr files of `folder` (not its subfolders), sorted by name.
    static QStringList hdrisIn(const QString& folder);

    // Lists `folder`'s HDRIs and remembers it; "" lists none.
    void setFolder(const QString& folder);
    QString folder() const { return m_folder; }
    // Re-reads the recent HDRIs from the settings (after an HDRI was opened or failed).
    void refreshRecent();
    // Shows only HDRIs whose file name contains `text` (case-insensitive) and that are in `groups`.
    void setFilter(const QString& text);
    void setShownGroups(int groups);

    QLineEdit* searchField() const { return m_search; }
    QComboBox* groupBox() const { return m_groups; }
    QPushButton* folderButton() const { return m_folderButton; }
    QListWidget* list() const { return m_list; }
    QListWidgetItem* itemFor(const QString& path) const;
    QStringList listedPaths(int groups = BuiltIn | Recent | Folder) const;
    QStringList visiblePaths() const;
    // The thumbnail shown for `path`: null while it is made; the broken tile when it failed.
    QImage thumbnail(const QString& path) const;
    bool isBroken(const QString& path) const;
    QString currentPath() const; // the highlighted one: the look's environment, when listed
    bool thumbnailsPending() const;
    HdriThumbnailLoader* loader() const { return m_loader; }

    // What a click does: emits hdriChosen(path) (the main window opens it as File > Open HDRI does).
    void choose(const QString& path);

signals:
    void hdriChosen(const QString& path);
    void thumbnailsFinished();

private:
    struct Entry {
        QString path;
        int groups = 0;
    };
    void rebuild();
    void chooseFolder();
    void showThumbnail(const QString& path, const QImage& image, const QString& error);
    void highlightCurrent();
    void applyFilter();
    QString toolTipFor(const Entry& entry) const;

    SceneDocument* m_document;
    QSettings& m_settings;
    HdriThumbnailLoader* m_loader;
    QLineEdit* m_search;
    QComboBox* m_groups;
    QPushButton* m_folderButton;
    QLabel* m_folderLabel;
    QListWidget* m_list;
    QString m_folder;
    QString m_highlighted; // the HDRI whose tile is highlighted
    QList<Entry> m_entries;
    QHash<QString, QImage> m_thumbnails; // made (or broken) ones, by absolute path
    QHash<QString, QString> m_errors;     // why a broken one is broken
    QHash<QString, int> m_groupsOf;       // Group bits of each listed path
    QSet<QString> m_requested;            // asked of the loader, not delivered yet or delivered
    QHash<QString, QDateTime> m_stamps;   // the file's time when its thumbnail was asked for
    QImage m_pendingImage, m_brokenImage;
};

} // namespace lookbench::editor
