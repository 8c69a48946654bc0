#pragma once
// A growable UBO of equally sized, aligned slots: one glNamedBufferSubData per frame uploads all of
// them and each draw binds its slot with glBindBufferRange. Grows by doubling, so a steady scene never
// allocates.

#include "gl/gl_objects.h"

#include <cstddef>
#include <vector>

namespace lookbench::render {

class SlotBuffer {
public:
    // Slots of `slotSize` bytes at the GL's uniform offset alignment.
    explicit SlotBuffer(std::size_t slotSize);
    void begin() { m_count = 0; }
    // Copies `data` (slotSize bytes) into the next slot; returns its index.
    int add(const void* data);
    void upload();
    void bind(GLuint binding, int slot) const;

private:
    gl::Buffer m_buffer;
    std::vector<unsigned char> m_staging;
    std::size_t m_capacityBytes = 0, m_stride = 0, m_slotSize = 0, m_count = 0;
};

} // namespace lookbench::render
