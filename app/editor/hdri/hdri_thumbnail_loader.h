#pragma once
// Makes HDRI thumbnails (editor/hdri/hdri_thumbnail.h) on one worker thread, in the order asked, and
// hands each to the UI thread as soon as it is done, so a folder of hundreds of HDRIs fills in
// progressively while the browser stays responsive. Nothing runs while the queue is empty.

#include <QFuture>
#include <QImage>
#include <QObject>
#include <QString>
#include <QStringList>

#include <memory>

namespace lookbench::editor {

class HdriThumbnailLoader : public QObject {
    Q_OBJECT
public:
    // `cacheFolder`: where thumbnails are kept between runs ("" keeps none). `width`: thumbnail width.
    HdriThumbnailLoader(QString cacheFolder, int width, QObject* parent = nullptr);
    ~HdriThumbnailLoader() override; // drops the queue and waits for the file in hand

    int width() const { return m_width; }
    // Queues `path`; loaded() follows on this object's thread.
    void request(const QString& path);
    // Drops what has not started yet; returns those paths (loaded() never comes for them).
    QStringList dropQueued();
    int pending() const { return m_pending; }
    int fromCache() const { return m_fromCache; }
    int made() const { return m_made; }

signals:
    // `image` null: the file could not be read, `error` says why ("<file>: <reason>").
    void loaded(const QString& path, const QImage& image, const QString& error);
    void idle(); // the last queued thumbnail has been delivered

private:
    struct Queue;
    void startWorker();
    void deliver(const QString& path, const QImage& image, const QString& error, bool fromCache);

    QString m_cacheFolder;
    int m_width;
    int m_pending = 0;
    int m_fromCache = 0;
    int m_made = 0;
    std::shared_ptr<Queue> m_queue;
    QFuture<void> m_worker;
};

} // namespace lookbench::editor
