#include "render/slot_buffer.h"

#include <algorithm>
#include <cstring>

namespace lookbench::render {
namespace {
std::size_t uniformAlignment()
{
    GLint a = 256;
    glGetIntegerv(GL_UNIFORM_BUFFER_OFFSET_ALIGNMENT, &a);
    return std::size_t(std::max(a, 16));
}
} // namespace

SlotBuffer::SlotBuffer(std::size_t slotSize) : m_slotSize(slotSize)
{
    const std::size_t alignment = uniformAlignment();
    m_stride = (slotSize + alignment - 1) / alignment * alignment;
}

int SlotBuffer::add(const void* data)
{
    if ((m_count + 1) * m_stride > m_staging.size())
        m_staging.resize(std::max<std::size_t>(m_staging.size() * 2, m_stride * 16));
    std::memcpy(m_staging.data() + m_count * m_stride, data, m_slotSize);
    return int(m_count++);
}

void SlotBuffer::upload()
{
    if (m_staging.size() > m_capacityBytes) {
        m_buffer = gl::createBuffer();
        m_capacityBytes = m_staging.size();
        glNamedBufferData(m_buffer.id(), GLsizeiptr(m_capacityBytes), nullptr, GL_DYNAMIC_DRAW);
    }
    if (m_count)
        glNamedBufferSubData(m_buffer.id(), 0, GLsizeiptr(m_count * m_stride), m_staging.data());
}

void SlotBuffer::bind(GLuint binding, int slot) const
{
    glBindBufferRange(GL_UNIFORM_BUFFER, binding, m_buffer.id(), GLintptr(std::size_t(slot) * m_stride),
                      GLsizeiptr(m_slotSize));
}

} // namespace lookbench::render
