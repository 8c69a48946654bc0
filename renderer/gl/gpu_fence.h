#pragma once
// A GL sync object marking everything the current context has queued so far. Sync objects are
// shared by the contexts of one share group, so another context can make its later commands wait
// for this point: the editor hands replaced environment maps from the UI context to the bake
// context this way, and the bake only writes into them after the UI's last frames read them.

#include <epoxy/gl.h>

namespace lookbench::gl {

class GpuFence {
public:
    // Fences the current context's queued work and flushes it, so that a wait in another context
    // can complete.
    static GpuFence afterQueuedWork();
    GpuFence() = default;
    GpuFence(GpuFence&& other) noexcept : m_sync(other.m_sync) { other.m_sync = nullptr; }
    GpuFence& operator=(GpuFence&& other) noexcept;
    GpuFence(const GpuFence&) = delete;
    GpuFence& operator=(const GpuFence&) = delete;
    ~GpuFence();

    // The current context's later commands wait on the GPU until the fenced work is done (no CPU wait).
    void gpuWait() const;

private:
    GLsync m_sync = nullptr;
};

} // namespace lookbench::gl
