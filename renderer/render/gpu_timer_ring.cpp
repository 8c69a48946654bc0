#include "render/gpu_timer_ring.h"

namespace lookbench::render {

GpuTimerRing::GpuTimerRing()
{
    for (auto& q : m_queries)
        q = gl::createQuery(GL_TIME_ELAPSED);
}

void GpuTimerRing::begin()
{
    glBeginQuery(GL_TIME_ELAPSED, m_queries[size_t(m_frame % kQueries)].id());
}

std::optional<double> GpuTimerRing::end(bool compiledPrograms)
{
    glEndQuery(GL_TIME_ELAPSED);
    const auto slot = size_t(m_frame % kQueries);
    m_pending[slot] = true;
    m_compiled[slot] = compiledPrograms;
    std::optional<double> ms;
    const auto oldest = size_t((m_frame + 1) % kQueries);
    if (m_pending[oldest]) {
        GLint available = 0;
        glGetQueryObjectiv(m_queries[oldest].id(), GL_QUERY_RESULT_AVAILABLE, &available);
        if (available) {
            GLuint64 ns = 0;
            glGetQueryObjectui64v(m_queries[oldest].id(), GL_QUERY_RESULT, &ns);
            if (!m_compiled[oldest])
                ms = double(ns) * 1e-6;
            m_pending[oldest] = false;
        }
    }
    ++m_frame;
    return ms;
}

} // namespace lookbench::render
