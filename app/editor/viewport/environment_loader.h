#pragma once
// Keeps the viewport's environment in step with the document: when the HDRI path changes, the file
// is loaded and sanitised on a worker thread (QtConcurrent), then baked on the viewport's bake thread
// (a shared GL context; BackgroundBaker), falling back to the viewport's own context.
// The old environment stays on screen until the new one is complete; a newer request supersedes an
// older one still loading; failures name the file.

#include "editor/document/scene_parts.h"

#include <QFutureWatcher>
#include <QObject>
#include <QString>

#include <memory>
#include <string>

namespace lookbench::editor {

class SceneDocument;
class ViewportWidget;

class EnvironmentLoader : public QObject {
    Q_OBJECT
public:
    EnvironmentLoader(SceneDocument* document, ViewportWidget* viewport, QObject* parent = nullptr);
    ~EnvironmentLoader() override;

    // The HDRI the document asks for ("" in the document resolves to the built-in default).
    QString wantedPath() const;
    QString bakedPath() const { return m_bakedPath; }
    bool isBusy() const { return !m_requested.isEmpty(); }

signals:
    void progress(const QString& text, int percent);
    void finished(const QString& text, bool ok);
    // The environment at `path` is on screen, or could not be loaded or baked.
    void environmentReady(const QString& path);
    void environmentFailed(const QString& path);
    // Issue 22: what the sun detection found in the loaded HDRI (math/sun_detection.h describeSun).
    void sunDetected(const QString& text, bool found);

private:
    struct Loaded;
    void sync();
    void start(const QString& path);
    void onLoaded();
    void bakePending();
    void onBaked(const QString& path, const QString& name, const std::string& error);

    SceneDocument* m_document;
    ViewportWidget* m_viewport;
    QFutureWatcher<std::shared_ptr<Loaded>> m_watcher;
    QString m_requested;   // being loaded or waiting for the GL context; "" when idle
    QString m_bakedPath;   // on screen now
    bool m_requestedSplit = false, m_bakedSplit = false; // EnvironmentSettings::splitSun of each (issue 22)
    QString m_failedPath;  // last failure: not retried until the document asks for another file
    std::shared_ptr<Loaded> m_pending;
};

} // namespace lookbench::editor
