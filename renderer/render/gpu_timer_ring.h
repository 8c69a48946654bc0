#pragma once
// GL_TIME_ELAPSED of whole frames through a ring of queries: each frame reads the oldest query that
// has finished, so measuring never waits for the GPU.

#include "gl/gl_objects.h"

#include <array>
#include <optional>

namespace lookbench::render {

class GpuTimerRing {
public:
    GpuTimerRing();
    void begin();
    // Ends this frame's query. `compiledPrograms`: the frame compiled programs, so it measured the
    // compiler, not the frame (and llvmpipe returns ~1e12 ns for a context's first frame): its result
    // is read but never reported. Returns the milliseconds of the oldest finished, reportable frame.
    std::optional<double> end(bool compiledPrograms);

private:
    static constexpr int kQueries = 3;
    std::array<gl::Query, kQueries> m_queries;
    std::array<bool, kQueries> m_pending{};
    std::array<bool, kQueries> m_compiled{};
    long long m_frame = 0;
};

} // namespace lookbench::render
