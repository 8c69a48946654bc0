#pragma once
// The model's ground occlusion bake (render/ground_occlusion.h) on a worker thread of its own, so that
// the frame asking for it is not held up (12 s for a 1M-triangle model; docs/shadows-and-reference.md).
// One bake at a time: a newer request cancels the running one at its next texel, and only the latest
// request's map is handed out. The worker runs at a lower OS priority (Linux nice +10), so that the UI
// thread and the GL driver's threads win the cores while it shares them. Plain C++, no Qt.

#include "render/ground_occlusion.h"

#include <atomic>
#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

namespace lookbench::render {

class GroundOcclusionJob {
public:
    // Runs on a bake thread after each finished row and when a bake ends (baked or cancelled): the
    // owner schedules a frame that picks the map up (take()). It must be thread-safe and quick.
    using Listener = std::function<void()>;

    GroundOcclusionJob();
    // Cancels the running bake and joins the worker (at most one texel's rays, or one BVH node's split).
    ~GroundOcclusionJob();
    GroundOcclusionJob(const GroundOcclusionJob&) = delete;
    GroundOcclusionJob& operator=(const GroundOcclusionJob&) = delete;

    // A call of the previous listener may still be running or about to run; only the destructor's
    // join guarantees none will.
    void setListener(Listener listener);
    // Asks for the map of `inputs` (inputs.model is model.get(); the job holds the model while it
    // bakes); supersedes every earlier request.
    void request(std::shared_ptr<const ModelData> model, const GroundOcclusionInputs& inputs);

    // Cancels the running bake and lets go of the model and its BVH (setModel: a new model).
    void forgetModel();

    struct Result {
        GroundOcclusionInputs inputs;
        GroundOcclusionMap map;
        double bakeMs = 0.0; // on the worker, BVH build included when the model was new
    };
    // The latest request's map once it is baked (handed out once), else nothing.
    std::optional<Result> take();
    // Blocks until the latest request is baked (take() then has it, unless taken already).
    void wait();

    struct Status {
        bool running = false;   // a bake is on the worker or waiting for it
        bool ready = false;     // a baked map waits for take()
        float fraction = 0.0f;  // rows of the running bake done
        int baked = 0;          // bakes finished since construction
        int cancelled = 0;      // bakes superseded before they finished
        double lastBakeMs = 0.0;
    };
    Status status() const;

private:
    struct Request {
        std::shared_ptr<const ModelData> model;
        GroundOcclusionInputs inputs;
    };
    void run();
    void notify() const;

    mutable std::mutex m_mutex;
    std::condition_variable m_wake;  // a request or quit, for the worker
    std::condition_variable m_idle;  // a bake ended, for wait()
    std::optional<Request> m_pending;
    std::optional<Result> m_result;
    bool m_running = false, m_quit = false, m_forget = false;
    int m_baked = 0, m_cancelled = 0;
    double m_lastBakeMs = 0.0;
    Listener m_listener;
    std::atomic<bool> m_cancel{false};
    // Set only for a different model, forgetModel and the destructor: a new pose of the same model
    // lets a BVH build under way finish (the next bake reuses it).
    std::atomic<bool> m_cancelModel{false};
    const ModelData* m_runningModel = nullptr; // the running bake's model, under m_mutex
    std::atomic<int> m_rowsDone{0};
    std::atomic<int> m_rows{1};
    // Touched by the worker only: the BVH stays while only a pose changes; the model it was built from
    // is held, so no other model can take its address.
    GroundOcclusionBaker m_baker;
    std::shared_ptr<const ModelData> m_bakerModel;
    std::thread m_worker; // last: started once the rest exists
};

} // namespace lookbench::render
