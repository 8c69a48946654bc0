#pragma once
// Preset library dock: the presets as a grid of thumbnails rendered under the fixed reference rig
// (renderer/preview/thumbnail_rig.h), a search field that filters by name, category, description
// and tags, and "apply" by a click or by dragging a preset onto the viewport (the drag carries the
// preset's JSON as a file URL, which the main window opens as it opens any dropped material).
//
// The user's own presets (editor/presets/user_preset_library.h) come first, badged "USER"; their
// context menu renames or deletes them (after a confirmation). Built-ins are never written.
//
// Thumbnails of built-ins come from a cache folder (PNG files named by a hash of the preset file's
// content, the rig version and the size); a user preset keeps its own thumbnail.png, re-rendered
// when its material.json is newer. Missing ones are rendered on a worker thread in a headless EGL
// context of its own (the renderer is Qt-free and needs no widget's context).

#include "editor/presets/preset_tile.h"
#include "editor/presets/user_preset_library.h"
#include "material/preset_library.h"

#include <QFuture>
#include <QImage>
#include <QString>
#include <QWidget>

#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

class QLineEdit;
class QListWidget;
class QListWidgetItem;
class QMimeData;
class QToolButton;

namespace lookbench::editor {

class PresetLibraryPanel : public QWidget {
    Q_OBJECT
public:
    // `presets`: the built-ins to show (by default the installed library). `cacheFolder`: where their
    // thumbnails are kept (by default <QStandardPaths::CacheLocation>/thumbnails). `userFolder`: the
    // user library (empty: none). Rendering starts at once.
    explicit PresetLibraryPanel(QWidget* parent = nullptr, std::vector<PresetEntry> presets = builtIn(),
                                QString cacheFolder = defaultCacheFolder(), int thumbnailSize = 96,
                                QString userFolder = {});
    ~PresetLibraryPanel() override; // stops and waits for the worker

    static std::vector<PresetEntry> builtIn();
    static QString defaultCacheFolder();
    // "<sha1 of the file's bytes, the rig version and the size>.png"; empty if the file cannot be read.
    static QString cacheFileName(const QString& jsonPath, int thumbnailSize);

    QLineEdit* searchField() const { return m_search; }
    QListWidget* list() const { return m_list; }
    QToolButton* saveAsPresetButton() const { return m_saveButton; }
    // Shows only presets whose name, id, category, description or a tag contains `text`
    // (case-insensitive); "" shows all.
    void setFilter(const QString& text);
    QStringList visiblePresetIds() const;
    QListWidgetItem* itemFor(const QString& id) const;
    // The thumbnail shown for `id` (null until it is loaded or rendered).
    QImage thumbnail(const QString& id) const;
    QString jsonPathOf(const QString& id) const;

    // The user library ("" ids when there is none). User preset ids are "user/<folder>".
    const UserPresetLibrary* userLibrary() const { return m_user ? &*m_user : nullptr; }
    bool isUserPreset(const QString& id) const;
    QString userPresetId(const QString& jsonPath) const; // "" when it is none of them
    // Re-reads the user library: new presets appear, deleted ones go, stale thumbnails re-render.
    void reloadUserPresets();
    // Renames / deletes a user preset (deleting asks first; see setConfirm). False with *error
    // (or "" when the user said no or the before-change hook refused).
    bool renameUserPreset(const QString& id, const QString& newName, QString* error = nullptr);
    bool deleteUserPreset(const QString& id, QString* error = nullptr);
    // Asked before a delete (default: a message box). Return true to go on.
    void setConfirm(std::function<bool(const QString& question)> confirm) { m_confirm = std::move(confirm); }
    // Asked before a user preset's files change (the main window saves or declines an open,
    // modified copy). Return false to leave the preset alone.
    void setBeforeUserPresetChange(std::function<bool(const QString& jsonPath)> hook) { m_beforeChange = std::move(hook); }

    // Emits presetApplied with the preset's JSON path (what a click does).
    void applyPreset(const QString& id);
    // What a drag of `id` carries: its JSON as a file URL, plus the id as text.
    QMimeData* createDragData(const QString& id) const;

    int thumbnailsFromCache() const { return m_fromCache; }
    int thumbnailsRendered() const { return m_rendered; }
    bool thumbnailsPending() const { return m_pending > 0; }

signals:
    void presetApplied(const QString& jsonPath);
    // A .gltf, .glb or .zip dropped on the panel: import a material from it.
    void importRequested(const QString& path);
    void saveAsPresetRequested(); // the dock's "Save as preset..." button or menu entry
    void userPresetRenamed(const QString& oldJsonPath, const QString& newJsonPath);
    void userPresetAboutToBeDeleted(const QString& jsonPath); // confirmed; its files are still there
    void userPresetDeleted(const QString& jsonPath);
    void thumbnailsFinished();
    void message(const QString& text); // a preset that could not be read or rendered, naming its file

protected:
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dropEvent(QDropEvent* event) override;

private:
    struct Preset {
        QString id, jsonPath, cachePath;
        PresetTileText text;
        QImage thumbnail;
    };
    struct Job {
        QString id;
        std::string jsonPath;
        QString cachePath;
        bool createFolder; // the cache folder may be made; a user preset's folder never is
    };
    // Adds the list item (at `row`, -1: the end) and loads or queues its thumbnail.
    void addPreset(const PresetEntry& entry, const QString& cacheFolder, int row);
    void queueRender(const Preset& preset);
    void startWorker();
    void showThumbnail(const QString& id, const QImage& image, const QString& error);
    void refreshGrid();
    void showContextMenu(const QPoint& at);
    const Preset* find(const QString& id) const;
    Preset* find(const QString& id);

    QLineEdit* m_search = nullptr;
    QToolButton* m_saveButton = nullptr;
    QListWidget* m_list = nullptr;
    std::vector<Preset> m_presets;
    std::optional<UserPresetLibrary> m_user;
    int m_size;
    int m_fromCache = 0;
    int m_rendered = 0;
    int m_pending = 0;
    QString m_lastError;
    std::vector<Job> m_queue; // waiting for the worker
    std::function<bool(const QString&)> m_confirm;
    std::function<bool(const QString&)> m_beforeChange;
    std::shared_ptr<std::atomic<bool>> m_cancel = std::make_shared<std::atomic<bool>>(false);
    QFuture<void> m_worker;
};

} // namespace lookbench::editor
