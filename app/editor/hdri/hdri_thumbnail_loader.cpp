#include "editor/hdri/hdri_thumbnail_loader.h"

#include "editor/hdri/hdri_thumbnail.h"

#include <QMutex>
#include <QMutexLocker>
#include <QtConcurrent/QtConcurrentRun>

#include <deque>

namespace lookbench::editor {

struct HdriThumbnailLoader::Queue {
    QMutex mutex;
    std::deque<QString> paths;
    bool running = false; // a worker is draining the queue
    bool stop = false;
};

HdriThumbnailLoader::HdriThumbnailLoader(QString cacheFolder, int width, QObject* parent)
    : QObject(parent), m_cacheFolder(std::move(cacheFolder)), m_width(width), m_queue(std::make_shared<Queue>())
{
}

HdriThumbnailLoader::~HdriThumbnailLoader()
{
    {
        QMutexLocker lock(&m_queue->mutex);
        m_queue->stop = true;
        m_queue->paths.clear();
    }
    m_worker.waitForFinished(); // what it posts after this is dropped with the object
}

void HdriThumbnailLoader::request(const QString& path)
{
    ++m_pending;
    QMutexLocker lock(&m_queue->mutex);
    m_queue->paths.push_back(path);
    if (!m_queue->running) {
        m_queue->running = true;
        lock.unlock();
        startWorker();
    }
}

QStringList HdriThumbnailLoader::dropQueued()
{
    QStringList dropped;
    {
        QMutexLocker lock(&m_queue->mutex);
        for (const QString& path : m_queue->paths)
            dropped << path;
        m_queue->paths.clear();
    }
    m_pending -= int(dropped.size());
    if (!dropped.isEmpty() && m_pending == 0)
        emit idle();
    return dropped;
}

void HdriThumbnailLoader::startWorker()
{
    auto queue = m_queue;
    const QString cacheFolder = m_cacheFolder;
    const int width = m_width;
    // `this` outlives the worker (the destructor waits for it), so posting to it is safe.
    m_worker = QtConcurrent::run([this, queue, cacheFolder, width] {
        for (;;) {
            QString path;
            {
                QMutexLocker lock(&queue->mutex);
                if (queue->stop || queue->paths.empty()) {
                    queue->running = false;
                    return;
                }
                path = queue->paths.front();
                queue->paths.pop_front();
            }
            const HdriThumbnail thumbnail = loadOrMakeHdriThumbnail(path, cacheFolder, width);
            QMetaObject::invokeMethod(
                this, [this, path, thumbnail] { deliver(path, thumbnail.image, thumbnail.error, thumbnail.fromCache); },
                Qt::QueuedConnection);
        }
    });
}

void HdriThumbnailLoader::deliver(const QString& path, const QImage& image, const QString& error, bool fromCache)
{
    --m_pending;
    if (!image.isNull())
        ++(fromCache ? m_fromCache : m_made);
    emit loaded(path, image, error);
    if (m_pending == 0)
        emit idle();
}

} // namespace lookbench::editor
