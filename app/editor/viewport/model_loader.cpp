#include "editor/viewport/model_loader.h"

#include "editor/document/scene_document.h"
#include "editor/viewport/viewport_widget.h"
#include "gltf/gltf_loader.h"

#include <QFileInfo>
#include <QPointer>
#include <QtConcurrent/QtConcurrentRun>

namespace lookbench::editor {
namespace {
constexpr size_t kCachedModels = 3; // enough for undo / redo between a few models
}

struct ModelLoader::Result {
    QString path;
    std::shared_ptr<const ModelData> model;
    std::string error;
};

ModelLoader::ModelLoader(SceneDocument* document, ViewportWidget* viewport, QObject* parent)
    : QObject(parent), m_document(document), m_viewport(viewport)
{
    connect(&m_watcher, &QFutureWatcher<std::shared_ptr<Result>>::finished, this, &ModelLoader::onFinished);
    connect(m_document, &SceneDocument::changed, this, [this](SceneParts parts) {
        if (parts & ScenePart::Objects)
            sync();
    });
}

ModelLoader::~ModelLoader()
{
    cancel();
    m_watcher.waitForFinished();
}

void ModelLoader::open(const QString& path)
{
    if (m_watcher.isRunning()) {
        emit finished(tr("A model is still loading; cancel it first"), false);
        return;
    }
    const QString absolute = QFileInfo(path).absoluteFilePath();
    m_recordOnSuccess = true;
    m_cancel = std::make_shared<std::atomic<bool>>(false);
    emit progress(tr("Loading %1...").arg(QFileInfo(path).fileName()), 0);
    const QPointer<ModelLoader> self(this);
    auto cancelFlag = m_cancel;
    m_watcher.setFuture(QtConcurrent::run([absolute, cancelFlag, self] {
        auto result = std::make_shared<Result>();
        result->path = absolute;
        GltfLoadOptions options;
        options.cancel = cancelFlag.get();
        options.progress = [self](float fraction) {
            // From the worker: hop to the UI thread; `self` guards against a closed window.
            QMetaObject::invokeMethod(self.data(), [self, fraction] {
                if (self)
                    self->reportProgress(fraction);
            }, Qt::QueuedConnection);
        };
        if (auto model = loadGltf(absolute.toStdString(), options, &result->error))
            result->model = std::make_shared<const ModelData>(std::move(*model));
        return result;
    }));
}

void ModelLoader::cancel()
{
    if (m_cancel)
        m_cancel->store(true);
}

void ModelLoader::reportProgress(float fraction)
{
    if (m_watcher.isRunning())
        emit progress(tr("Loading model..."), int(fraction * 100.0f));
}

void ModelLoader::onFinished()
{
    const std::shared_ptr<Result> result = m_watcher.result();
    if (!result->model) {
        emit finished(tr("Could not open the model: %1").arg(QString::fromStdString(result->error)), false);
        return;
    }
    if (m_cache.size() >= kCachedModels)
        m_cache.erase(m_cache.begin());
    m_cache[result->path] = result->model;
    const QString name = QFileInfo(result->path).fileName();
    const size_t warnings = result->model->warnings.size();
    emit finished(warnings ? tr("%1 loaded with %2 warning(s): %3").arg(name).arg(warnings)
                                 .arg(QString::fromStdString(result->model->warnings.front()))
                           : tr("%1 loaded").arg(name),
                  true);
    if (m_recordOnSuccess) {
        m_recordOnSuccess = false;
        const std::string path = result->path.toStdString();
        m_document->edit(tr("Open model %1").arg(name), [&](SceneDescription& d) {
            d.objects.modelPath = path;
            d.objects.showModel = true;
            if (m_staging)
                m_staging(d, *result->model);
        });
        sync();
        emit opened();
        return;
    }
    sync();
}

void ModelLoader::sync()
{
    const QString wanted = QString::fromStdString(m_document->scene().objects.modelPath);
    if (wanted == m_currentPath)
        return;
    if (wanted.isEmpty()) {
        m_current.reset();
    } else if (auto it = m_cache.find(wanted); it != m_cache.end()) {
        m_current = it->second;
    } else {
        // A path the cache no longer holds (e.g. redo long after): load it without a new undo step.
        if (!m_watcher.isRunning()) {
            open(wanted);
            m_recordOnSuccess = false;
        }
        return;
    }
    m_currentPath = wanted;
    m_viewport->setModel(m_current);
}

} // namespace lookbench::editor
