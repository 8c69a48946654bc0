#pragma once
// RAII owners for GL objects. Each owns one name, is move-only, and deletes it on destruction; the
// context that created the object must be current then (the editor guarantees this through
// QOpenGLContext::aboutToBeDestroyed, the headless tools by destroying the renderer first).

#include <epoxy/gl.h>

#include <chrono>
#include <utility>

namespace lookbench::gl {

template <typename Traits>
class Object {
public:
    Object() = default;
    explicit Object(GLuint name) : m_name(name) {}
    ~Object() { reset(); }
    Object(Object&& other) noexcept : m_name(std::exchange(other.m_name, 0)) {}
    Object& operator=(Object&& other) noexcept
    {
        if (this != &other) {
            reset();
            m_name = std::exchange(other.m_name, 0);
        }
        return *this;
    }
    Object(const Object&) = delete;
    Object& operator=(const Object&) = delete;

    GLuint id() const { return m_name; }
    explicit operator bool() const { return m_name != 0; }
    void reset()
    {
        if (m_name)
            Traits::destroy(m_name);
        m_name = 0;
    }

private:
    GLuint m_name = 0;
};

struct TextureTraits { static void destroy(GLuint n) { glDeleteTextures(1, &n); } };
struct BufferTraits { static void destroy(GLuint n) { glDeleteBuffers(1, &n); } };
struct FramebufferTraits { static void destroy(GLuint n) { glDeleteFramebuffers(1, &n); } };
struct RenderbufferTraits { static void destroy(GLuint n) { glDeleteRenderbuffers(1, &n); } };
struct VertexArrayTraits { static void destroy(GLuint n) { glDeleteVertexArrays(1, &n); } };
struct ProgramTraits { static void destroy(GLuint n) { glDeleteProgram(n); } };
struct ShaderTraits { static void destroy(GLuint n) { glDeleteShader(n); } };
struct QueryTraits { static void destroy(GLuint n) { glDeleteQueries(1, &n); } };
struct SamplerTraits { static void destroy(GLuint n) { glDeleteSamplers(1, &n); } };

using Texture = Object<TextureTraits>;
using Buffer = Object<BufferTraits>;
using Framebuffer = Object<FramebufferTraits>;
using Renderbuffer = Object<RenderbufferTraits>;
using VertexArray = Object<VertexArrayTraits>;
using Program = Object<ProgramTraits>;
using Shader = Object<ShaderTraits>;
using Query = Object<QueryTraits>;
using Sampler = Object<SamplerTraits>;

// DSA creation helpers (GL 4.5).
inline Texture createTexture(GLenum target)
{
    GLuint n = 0;
    glCreateTextures(target, 1, &n);
    return Texture(n);
}
inline Buffer createBuffer()
{
    GLuint n = 0;
    glCreateBuffers(1, &n);
    return Buffer(n);
}
inline Framebuffer createFramebuffer()
{
    GLuint n = 0;
    glCreateFramebuffers(1, &n);
    return Framebuffer(n);
}
inline Renderbuffer createRenderbuffer()
{
    GLuint n = 0;
    glCreateRenderbuffers(1, &n);
    return Renderbuffer(n);
}
inline VertexArray createVertexArray()
{
    GLuint n = 0;
    glCreateVertexArrays(1, &n);
    return VertexArray(n);
}
inline Query createQuery(GLenum target)
{
    GLuint n = 0;
    glCreateQueries(target, 1, &n);
    return Query(n);
}
inline Sampler createSampler()
{
    GLuint n = 0;
    glCreateSamplers(1, &n);
    return Sampler(n);
}

// Measures GPU time of the commands between begin() and end() with GL_TIME_ELAPSED.
// milliseconds() waits for the result, so read it after the work you want overlapped is queued.
class GpuTimer {
public:
    GpuTimer() : m_query(createQuery(GL_TIME_ELAPSED)) {}
    void begin() { glBeginQuery(GL_TIME_ELAPSED, m_query.id()); }
    void end() { glEndQuery(GL_TIME_ELAPSED); }
    double milliseconds() const
    {
        GLuint64 ns = 0;
        glGetQueryObjectui64v(m_query.id(), GL_QUERY_RESULT, &ns);
        return double(ns) * 1e-6;
    }

private:
    Query m_query;
};

// Times one pass of offline work (a bake, a LUT): glFinish before and after, so the wall-clock
// interval is the time the GL implementation took to complete it, and a GL_TIME_ELAPSED query
// alongside. The fences stall the pipeline, so never use this per frame. Mesa's llvmpipe runs
// compute dispatches outside its timer-query bookkeeping (its TIME_ELAPSED reads ~0 for them), so
// the fenced time is the number to report; the query is kept for drivers where both agree.
class FencedPassTimer {
public:
    void begin()
    {
        glFinish();
        m_query.begin();
        m_start = std::chrono::steady_clock::now();
    }
    void end()
    {
        m_query.end();
        glFinish();
        m_wallMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - m_start).count();
    }
    double wallMilliseconds() const { return m_wallMs; }
    double queryMilliseconds() const { return m_query.milliseconds(); }

private:
    GpuTimer m_query;
    std::chrono::steady_clock::time_point m_start;
    double m_wallMs = 0.0;
};

} // namespace lookbench::gl
