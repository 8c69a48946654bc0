#include "render/ground_occlusion_job.h"

#include "render/worker_priority.h"

#include <chrono>
#include <exception>

namespace lookbench::render {

GroundOcclusionJob::GroundOcclusionJob() : m_worker([this] { run(); }) {}

GroundOcclusionJob::~GroundOcclusionJob()
{
    {
        std::lock_guard lock(m_mutex);
        m_quit = true;
        m_pending.reset();
        m_cancel.store(true);
        m_cancelModel.store(true);
    }
    m_wake.notify_all();
    m_worker.join();
}

void GroundOcclusionJob::setListener(Listener listener)
{
    std::lock_guard lock(m_mutex);
    m_listener = std::move(listener);
}

void GroundOcclusionJob::notify() const
{
    Listener listener;
    {
        std::lock_guard lock(m_mutex);
        listener = m_listener;
    }
    if (listener)
        listener();
}

void GroundOcclusionJob::request(std::shared_ptr<const ModelData> model, const GroundOcclusionInputs& inputs)
{
    {
        std::lock_guard lock(m_mutex);
        const bool otherModel = model.get() != m_runningModel;
        m_pending = Request{std::move(model), inputs};
        m_result.reset(); // an older request's map is stale now
        if (m_running) {
            m_cancel.store(true);
            if (otherModel)
                m_cancelModel.store(true);
        }
    }
    m_wake.notify_all();
}

void GroundOcclusionJob::forgetModel()
{
    {
        std::lock_guard lock(m_mutex);
        m_pending.reset();
        m_result.reset();
        m_forget = true;
        if (m_running) {
            m_cancel.store(true);
            m_cancelModel.store(true);
        }
    }
    m_wake.notify_all();
}

std::optional<GroundOcclusionJob::Result> GroundOcclusionJob::take()
{
    std::lock_guard lock(m_mutex);
    std::optional<Result> out = std::move(m_result);
    m_result.reset();
    return out;
}

void GroundOcclusionJob::wait()
{
    std::unique_lock lock(m_mutex);
    m_idle.wait(lock, [this] { return !m_pending && !m_running; });
}

GroundOcclusionJob::Status GroundOcclusionJob::status() const
{
    std::lock_guard lock(m_mutex);
    Status s;
    s.running = m_running || m_pending.has_value();
    s.ready = m_result.has_value();
    s.fraction = m_running ? float(m_rowsDone.load()) / float(std::max(1, m_rows.load())) : 0.0f;
    s.baked = m_baked;
    s.cancelled = m_cancelled;
    s.lastBakeMs = m_lastBakeMs;
    return s;
}

void GroundOcclusionJob::run()
{
    lowerThisThreadsPriority();
    GroundOcclusionBakeControl control;
    control.cancel = &m_cancel;
    control.cancelModel = &m_cancelModel;
    control.rowDone = [this] {
        m_rowsDone.fetch_add(1);
        notify();
    };
    for (;;) {
        Request request;
        {
            std::unique_lock lock(m_mutex);
            m_wake.wait(lock, [this] { return m_quit || m_forget || m_pending.has_value(); });
            if (m_quit)
                return;
            if (m_forget) {
                m_forget = false;
                lock.unlock();
                m_baker.forgetModel();
                m_bakerModel.reset();
                continue;
            }
            request = std::move(*m_pending);
            m_pending.reset();
            m_running = true;
            m_cancel.store(false); // under the lock: a request() from now on cancels this bake
            m_cancelModel.store(false);
            m_runningModel = request.model.get();
            m_rowsDone.store(0);
            m_rows.store(std::max(1, request.inputs.settings.size));
        }
        if (m_bakerModel != request.model)
            m_baker.forgetModel();
        m_bakerModel = request.model;
        const auto start = std::chrono::steady_clock::now();
        GroundOcclusionMap map;
        try {
            map = m_baker.bake(request.inputs, control);
        } catch (const std::exception&) {
            // Out of memory for the BVH or the rays' helpers: no map (no occlusion), never a dead worker.
            m_baker.forgetModel();
            m_bakerModel.reset();
            map = {};
        }
        const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        {
            std::lock_guard lock(m_mutex);
            m_running = false;
            m_runningModel = nullptr;
            if (m_cancel.load()) {
                ++m_cancelled;
            } else {
                m_result = Result{request.inputs, std::move(map), ms};
                ++m_baked;
                m_lastBakeMs = ms;
            }
        }
        m_idle.notify_all();
        notify();
    }
}

} // namespace lookbench::render
