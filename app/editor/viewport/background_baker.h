#pragma once
// Bakes environments off the UI thread: a worker thread owns a GL context in the viewport context's
// share group (Qt creates it; app/ still makes no GL call), runs IblBaker there, and hands the
// finished maps back on the UI thread. Textures are shared objects, so the viewport draws them as is.

#include "gl/gpu_fence.h"
#include "ibl/ibl_baker.h"

#include <QObject>
#include <QThread>

#include <functional>
#include <memory>
#include <string>

class QOffscreenSurface;
class QOpenGLContext;

namespace lookbench::editor {

class BackgroundBaker : public QObject {
    Q_OBJECT
public:
    // Call on the UI thread while `share` is valid. isValid() is false if no shared context could
    // be made (the viewport then bakes in its own context, on the UI thread).
    explicit BackgroundBaker(QOpenGLContext* share, QObject* parent = nullptr);
    // Waits for a running bake, then releases the worker's GL objects in its own context.
    ~BackgroundBaker() override;
    bool isValid() const { return m_valid; }

    // `done` runs on the UI thread with the maps (complete on the GPU: IblBaker::bake returns after
    // its fenced pass timers) or an error. Bakes run one after the other, in request order.
    using Done = std::function<void(std::shared_ptr<EnvironmentMaps> maps, std::string error)>;
    void bake(std::shared_ptr<const HdrImage> image, const BakeSettings& settings, Done done);
    // Hands back maps nothing draws any more (`maps` the only reference): later bakes of the same
    // sizes write into their textures instead of allocating (IblBaker::recycle). The worker waits
    // on `lastUse` (fenced in the context that drew them) before anything touches them.
    void recycle(std::shared_ptr<EnvironmentMaps> maps, std::shared_ptr<gl::GpuFence> lastUse);

private:
    struct Worker;
    QThread m_thread;
    QOpenGLContext* m_context = nullptr;   // lives on m_thread
    QOffscreenSurface* m_surface = nullptr; // made on the UI thread, as Qt requires
    std::unique_ptr<Worker> m_worker;       // touched only on m_thread
    QObject* m_workerAnchor = nullptr;      // a QObject on m_thread that queued work runs in
    bool m_valid = false;
};

} // namespace lookbench::editor
