#pragma once
// Loads glTF models on a worker thread with progress and cancel, and keeps the viewport's model in
// step with the document's modelPath (undo of "Open model" removes it, redo brings it back from a
// small cache without reloading).

#include "editor/document/scene_parts.h"

#include <QFutureWatcher>
#include <QObject>
#include <QString>

#include <atomic>
#include <functional>
#include <map>
#include <memory>

namespace lookbench {
struct ModelData;
struct SceneDescription;
}

namespace lookbench::editor {

class SceneDocument;
class ViewportWidget;

class ModelLoader : public QObject {
    Q_OBJECT
public:
    ModelLoader(SceneDocument* document, ViewportWidget* viewport, QObject* parent = nullptr);
    ~ModelLoader() override;

    // Loads `path`; on success records "Open model" in the document (undoable) and shows it.
    void open(const QString& path);
    void cancel();
    bool isBusy() const { return m_watcher.isRunning(); }
    std::shared_ptr<const ModelData> current() const { return m_current; }
    // What else the "Open model" step does to the scene (MainWindow: stage it, issue 19).
    using Staging = std::function<void(SceneDescription&, const ModelData&)>;
    void setStaging(Staging staging) { m_staging = std::move(staging); }

signals:
    void progress(const QString& text, int percent);
    void finished(const QString& text, bool ok);
    void opened(); // after an open() recorded its step and the model is on screen (to frame it)

private:
    struct Result;
    void sync();
    void onFinished();
    void reportProgress(float fraction);

    SceneDocument* m_document;
    ViewportWidget* m_viewport;
    QFutureWatcher<std::shared_ptr<Result>> m_watcher;
    std::shared_ptr<std::atomic<bool>> m_cancel;
    std::map<QString, std::shared_ptr<const ModelData>> m_cache;
    std::shared_ptr<const ModelData> m_current;
    QString m_currentPath;
    bool m_recordOnSuccess = false;
    Staging m_staging;
};

} // namespace lookbench::editor
