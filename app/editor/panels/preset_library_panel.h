#pragma once
// Preset library dock: the presets as a grid of thumbnails rendered under the fixed reference rig
// (renderer/preview/thumbnail_rig.h), a search field that filters by name, and "apply" by a click or
// by dragging a preset onto the viewport (the drag carries the preset's JSON as a file URL, which the
// main window opens as it opens any dropped material).
//
// Thumbnails come from a cache folder (PNG files named by a hash of the preset file's content, the
// rig version and the size), or are rendered on a worker thread in a headless EGL context of its own
// (the renderer is Qt-free and needs no widget's context), then written to the cache.

#include "material/preset_library.h"

#include <QFuture>
#include <QImage>
#include <QString>
#include <QWidget>

#include <atomic>
#include <memory>
#include <vector>

class QLineEdit;
class QListWidget;
class QListWidgetItem;
class QMimeData;

namespace lookbench::editor {

class PresetLibraryPanel : public QWidget {
    Q_OBJECT
public:
    // `presets`: what to show (by default the built-in library). `cacheFolder`: where thumbnails are
    // kept (by default <QStandardPaths::CacheLocation>/thumbnails). Rendering starts at once.
    explicit PresetLibraryPanel(QWidget* parent = nullptr, std::vector<PresetEntry> presets = builtIn(),
                                QString cacheFolder = defaultCacheFolder(), int thumbnailSize = 96);
    ~PresetLibraryPanel() override; // stops and waits for the worker

    static std::vector<PresetEntry> builtIn();
    static QString defaultCacheFolder();
    // "<sha1 of the file's bytes, the rig version and the size>.png"; empty if the file cannot be read.
    static QString cacheFileName(const QString& jsonPath, int thumbnailSize);

    QLineEdit* searchField() const { return m_search; }
    QListWidget* list() const { return m_list; }
    // Shows only presets whose name or id contains `text` (case-insensitive); "" shows all.
    void setFilter(const QString& text);
    QStringList visiblePresetIds() const;
    QListWidgetItem* itemFor(const QString& id) const;
    // The thumbnail shown for `id` (null until it is loaded or rendered).
    QImage thumbnail(const QString& id) const;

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
    void thumbnailsFinished();
    void message(const QString& text); // a preset that could not be read or rendered, naming its file

protected:
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dropEvent(QDropEvent* event) override;

private:
    struct Preset {
        QString id, name, jsonPath, cachePath;
        QImage thumbnail;
    };
    void startRendering(const std::vector<int>& indices);
    void showThumbnail(int index, const QImage& image, const QString& error);
    const Preset* find(const QString& id) const;

    QLineEdit* m_search = nullptr;
    QListWidget* m_list = nullptr;
    std::vector<Preset> m_presets;
    int m_size;
    int m_fromCache = 0;
    int m_rendered = 0;
    int m_pending = 0;
    QString m_lastError;
    std::shared_ptr<std::atomic<bool>> m_cancel = std::make_shared<std::atomic<bool>>(false);
    QFuture<void> m_worker;
};

} // namespace lookbench::editor
