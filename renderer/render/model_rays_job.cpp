#include "render/model_rays_job.h"

#include "render/worker_priority.h"

#include <exception>
#include <system_error>

namespace lookbench::render {

ModelRaysJob::ModelRaysJob(std::shared_ptr<const ModelData> model, std::function<void()> done)
    : m_model(std::move(model))
{
    try {
        m_thread = std::thread([this, done = std::move(done)] {
            lowerThisThreadsPriority();
            try {
                m_rays = buildModelRays(*m_model, &m_cancel);
            } catch (const std::exception&) {
                m_rays = nullptr; // out of memory: the reference then shows the model as not there
            }
            if (m_cancel.load())
                return;
            m_finished = true;
            if (done)
                done();
        });
    } catch (const std::system_error&) {
        // No thread to be had: build here, as the headless path does.
        m_rays = buildModelRays(*m_model);
        m_finished = true;
    }
}

ModelRaysJob::~ModelRaysJob()
{
    m_cancel = true;
    if (m_thread.joinable())
        m_thread.join();
}

std::shared_ptr<const ModelRays> ModelRaysJob::rays() const
{
    return m_finished.load() ? m_rays : nullptr;
}

} // namespace lookbench::render
