#include "editor/viewport/background_baker.h"

#include <QOffscreenSurface>
#include <QOpenGLContext>

namespace lookbench::editor {

// Renderer objects of the worker's context; created on first use, destroyed in that context.
struct BackgroundBaker::Worker {
    std::unique_ptr<ShaderLibrary> shaders;
    std::unique_ptr<IblBaker> baker;
};

BackgroundBaker::BackgroundBaker(QOpenGLContext* share, QObject* parent)
    : QObject(parent), m_worker(std::make_unique<Worker>())
{
    m_surface = new QOffscreenSurface(nullptr, this);
    m_surface->setFormat(share->format());
    m_surface->create();
    m_context = new QOpenGLContext;
    m_context->setFormat(share->format());
    m_context->setShareContext(share);
    m_valid = m_surface->isValid() && m_context->create() && m_context->shareContext() == share;
    m_thread.setObjectName("lookbench-bake");
    m_workerAnchor = new QObject;
    m_context->moveToThread(&m_thread);
    m_workerAnchor->moveToThread(&m_thread);
    m_thread.start();
}

BackgroundBaker::~BackgroundBaker()
{
    // Runs after any queued bake (same thread, FIFO); the GL objects die with their context current.
    QMetaObject::invokeMethod(
        m_workerAnchor,
        [this] {
            if (m_valid && m_context->makeCurrent(m_surface)) {
                m_worker.reset();
                m_context->doneCurrent();
            }
            delete m_context;
            m_context = nullptr;
        },
        Qt::BlockingQueuedConnection);
    m_thread.quit();
    m_thread.wait();
    delete m_workerAnchor;
}

void BackgroundBaker::bake(std::shared_ptr<const HdrImage> image, const BakeSettings& settings, Done done)
{
    QMetaObject::invokeMethod(m_workerAnchor, [this, image = std::move(image), settings, done = std::move(done)] {
        std::shared_ptr<EnvironmentMaps> maps;
        std::string error;
        if (!m_context->makeCurrent(m_surface)) {
            error = "the background GL context could not be made current";
        } else {
            try {
                if (!m_worker->baker) {
                    m_worker->shaders = std::make_unique<ShaderLibrary>();
                    m_worker->baker = std::make_unique<IblBaker>(*m_worker->shaders);
                }
                maps = std::make_shared<EnvironmentMaps>(m_worker->baker->bake(*image, settings));
            } catch (const std::exception& e) {
                error = e.what();
            }
            m_context->doneCurrent();
        }
        // Back on the UI thread; dropped if this object is gone by then.
        // Moved, so the last reference to the maps never stays on this thread, which has no current context.
        QMetaObject::invokeMethod(
            this, [done, maps = std::move(maps), error] { done(maps, error); }, Qt::QueuedConnection);
    });
}

void BackgroundBaker::recycle(std::shared_ptr<EnvironmentMaps> maps, std::shared_ptr<gl::GpuFence> lastUse)
{
    QMetaObject::invokeMethod(m_workerAnchor, [this, maps = std::move(maps), lastUse = std::move(lastUse)] {
        if (!m_context->makeCurrent(m_surface))
            return;
        lastUse->gpuWait();
        if (m_worker->baker)
            m_worker->baker->recycle(std::move(*maps));
        // Released here, with a context of the share group current (the functor may outlive this call).
        *maps = EnvironmentMaps{};
        *lastUse = gl::GpuFence{};
        m_context->doneCurrent();
    });
}

} // namespace lookbench::editor
