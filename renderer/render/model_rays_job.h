#pragma once
// A model's rays (render/ray_scene.h: its BVH in model space) built on a thread of their own, so that
// the editor's reference mode does not freeze the UI on a new model (1M triangles: seconds). One
// model a job, at the background priority of render/worker_priority.h; the destructor cancels the
// build at its next BVH node and joins. Plain C++, no Qt.

#include "render/ray_scene.h"

#include <atomic>
#include <functional>
#include <memory>
#include <thread>

namespace lookbench::render {

class ModelRaysJob {
public:
    // `done` runs on the build thread once the rays are ready (not when cancelled): it must be
    // thread-safe and quick (schedule a frame).
    ModelRaysJob(std::shared_ptr<const ModelData> model, std::function<void()> done);
    ~ModelRaysJob();
    ModelRaysJob(const ModelRaysJob&) = delete;
    ModelRaysJob& operator=(const ModelRaysJob&) = delete;

    const ModelData* model() const { return m_model.get(); }
    bool finished() const { return m_finished.load(); }
    // The rays once finished() (null before, or if the build failed).
    std::shared_ptr<const ModelRays> rays() const;

private:
    std::shared_ptr<const ModelData> m_model;
    std::shared_ptr<const ModelRays> m_rays; // written by the thread before m_finished is set
    std::atomic<bool> m_cancel{false}, m_finished{false};
    std::thread m_thread;
};

} // namespace lookbench::render
