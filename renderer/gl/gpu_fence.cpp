#include "gl/gpu_fence.h"

namespace lookbench::gl {

GpuFence GpuFence::afterQueuedWork()
{
    GpuFence f;
    f.m_sync = glFenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
    glFlush();
    return f;
}

GpuFence& GpuFence::operator=(GpuFence&& other) noexcept
{
    if (this != &other) {
        if (m_sync)
            glDeleteSync(m_sync);
        m_sync = other.m_sync;
        other.m_sync = nullptr;
    }
    return *this;
}

GpuFence::~GpuFence()
{
    if (m_sync)
        glDeleteSync(m_sync);
}

void GpuFence::gpuWait() const
{
    if (m_sync)
        glWaitSync(m_sync, 0, GL_TIMEOUT_IGNORED);
}

} // namespace lookbench::gl
