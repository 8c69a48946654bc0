#include "editor/viewport/environment_loader.h"

#include "editor/document/scene_document.h"
#include "editor/panels/environment_panel.h"
#include "editor/viewport/viewport_widget.h"
#include "image/box_downsample.h"
#include "image/hdr_image.h"
#include "math/sun_detection.h"

#include <QFileInfo>
#include <QPointer>
#include <QtConcurrent/QtConcurrentRun>

namespace lookbench::editor {

namespace {
// Wider HDRIs get a coarse preview bake first. Below this the full bake is over before a preview
// would be on screen; above it the CPU reduction and the upload of the source make the full bake
// slow on a CPU-only machine (measured: docs/performance.md).
constexpr int kPreviewAboveWidth = 2048;
constexpr int kPreviewWidth = 512;
} // namespace

struct EnvironmentLoader::Loaded {
    QString path;
    std::optional<HdrImage> image;
    std::optional<HdrImage> preview; // box-reduced copy for the coarse first bake, wide HDRIs only
    std::string error;
    std::string sun; // describeSun of the image (issue 22)
    bool sunFound = false;
};

EnvironmentLoader::EnvironmentLoader(SceneDocument* document, ViewportWidget* viewport, QObject* parent)
    : QObject(parent), m_document(document), m_viewport(viewport)
{
    connect(&m_watcher, &QFutureWatcher<std::shared_ptr<Loaded>>::finished, this, &EnvironmentLoader::onLoaded);
    connect(m_document, &SceneDocument::changed, this, [this](SceneParts parts) {
        if (parts & ScenePart::Environment)
            sync();
    });
    connect(m_viewport, &ViewportWidget::rendererInitialized, this, &EnvironmentLoader::bakePending,
            Qt::QueuedConnection);
    sync();
}

EnvironmentLoader::~EnvironmentLoader()
{
    m_watcher.waitForFinished(); // the worker only touches its own Loaded, but must not outlive us
}

QString EnvironmentLoader::wantedPath() const
{
    const std::string& path = m_document->scene().environment.hdriPath;
    return path.empty() ? defaultHdriPath() : QString::fromStdString(path);
}

void EnvironmentLoader::sync()
{
    const QString wanted = wantedPath();
    const bool split = m_document->scene().environment.splitSun;
    if ((wanted == m_requested && split == m_requestedSplit) ||
        (m_requested.isEmpty() && ((wanted == m_bakedPath && split == m_bakedSplit) || wanted == m_failedPath)))
        return;
    if (wanted.isEmpty()) {
        emit finished(tr("No built-in HDRI found (resources/hdri is missing)"), false);
        return;
    }
    start(wanted);
}

void EnvironmentLoader::start(const QString& path)
{
    m_requested = path;
    m_requestedSplit = m_document->scene().environment.splitSun;
    m_pending.reset();
    emit progress(tr("Loading %1...").arg(QFileInfo(path).fileName()), 10);
    if (m_watcher.isRunning())
        return; // onLoaded sees the newer request and starts it
    m_watcher.setFuture(QtConcurrent::run([path] {
        auto loaded = std::make_shared<Loaded>();
        loaded->path = path;
        HdrLoadReport report;
        loaded->image = loadHdri(path.toStdString(), &report, &loaded->error);
        if (loaded->image) {
            const SunDetection sun = detectSun(*loaded->image);
            loaded->sun = describeSun(sun);
            loaded->sunFound = sun.sun.present;
        }
        if (loaded->image && loaded->image->width > kPreviewAboveWidth) {
            int levels = 0;
            while ((loaded->image->width >> (levels + 1)) >= kPreviewWidth)
                ++levels;
            loaded->preview = boxDownsample(*loaded->image, levels);
        }
        return loaded;
    }));
}

void EnvironmentLoader::onLoaded()
{
    std::shared_ptr<Loaded> loaded = m_watcher.result();
    if (loaded->path != m_requested) {
        // Superseded while loading: start the file the document wants now.
        if (!m_requested.isEmpty())
            start(m_requested);
        return;
    }
    if (!loaded->image) {
        m_requested.clear();
        m_failedPath = loaded->path;
        emit finished(tr("Could not load the environment: %1").arg(QString::fromStdString(loaded->error)), false);
        emit environmentFailed(loaded->path);
        return;
    }
    emit sunDetected(QString::fromStdString(loaded->sun), loaded->sunFound);
    m_pending = std::move(loaded);
    bakePending();
}

void EnvironmentLoader::bakePending()
{
    if (!m_pending || !m_viewport->rendererReady())
        return; // baked once the viewport's context exists (rendererInitialized)
    const std::shared_ptr<Loaded> loaded = std::move(m_pending);
    const QString name = QFileInfo(loaded->path).fileName();
    const bool split = m_requestedSplit;
    emit progress(tr("Baking %1...").arg(name), 60);
    QPointer<EnvironmentLoader> self(this);
    // Bakes run in request order: the preview's coarse maps replace the old environment first, the
    // full ones follow. Without a background context both would block the UI, so only the full one runs.
    if (loaded->preview && m_viewport->bakesOffUiThread()) {
        auto preview = std::make_shared<const HdrImage>(std::move(*loaded->preview));
        m_viewport->bakeEnvironmentInBackground(
            std::move(preview), name.toStdString(),
            [self, path = loaded->path, name](const std::string& error) {
                if (self && error.empty() && self->m_requested == path)
                    emit self->progress(tr("Preview of %1 on screen; baking full quality...").arg(name), 80);
            },
            BakeQuality::Preview, split);
    }
    // Off the UI thread: the old environment stays on screen until the new maps arrive.
    auto image = std::make_shared<const HdrImage>(std::move(*loaded->image));
    m_viewport->bakeEnvironmentInBackground(std::move(image), name.toStdString(),
                                            [self, path = loaded->path, name, split](const std::string& error) {
                                                if (self) {
                                                    self->m_bakedSplit = split;
                                                    self->onBaked(path, name, error);
                                                }
                                            },
                                            BakeQuality::Full, split);
}

void EnvironmentLoader::onBaked(const QString& path, const QString& name, const std::string& error)
{
    if (m_requested == path)
        m_requested.clear();
    if (!error.empty()) {
        m_failedPath = path;
        emit finished(tr("Could not bake the environment: %1").arg(QString::fromStdString(error)), false);
        emit environmentFailed(path);
        return;
    }
    m_bakedPath = path;
    m_failedPath.clear();
    emit finished(tr("Environment: %1").arg(name), true);
    emit environmentReady(path);
    sync(); // the document may have moved on while this one baked
}

} // namespace lookbench::editor
