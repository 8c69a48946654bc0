#pragma once
// One MeshData on the GPU: a VAO over one interleaved VBO and a 32-bit IBO (DSA, GL 4.5). Attribute
// locations are fixed for every program: 0 position, 1 normal, 2 tangent, 3 uv0, 4 uv1.

#include "gl/gl_objects.h"
#include "geometry/mesh_bounds.h"
#include "geometry/mesh_data.h"

#include <glm/glm.hpp>

#include <cstddef>

namespace lookbench {

class GpuMesh {
public:
    GpuMesh() = default;
    explicit GpuMesh(const MeshData& mesh);

    // Issues one glDrawElements with the VAO bound (the caller has bound the program).
    void draw() const;

    bool empty() const { return m_indexCount == 0; }
    GLsizei indexCount() const { return m_indexCount; }
    bool hasTangents() const { return m_bounds.hasTangents; }
    std::size_t vertexBytes() const { return m_vertexBytes; }
    std::size_t indexBytes() const { return m_indexBytes; }
    const MeshBounds& bounds() const { return m_bounds; }

private:
    gl::VertexArray m_vao;
    gl::Buffer m_vertices;
    gl::Buffer m_indices;
    GLsizei m_indexCount = 0;
    GLenum m_mode = GL_TRIANGLES;
    std::size_t m_vertexBytes = 0;
    std::size_t m_indexBytes = 0;
    MeshBounds m_bounds;
};

} // namespace lookbench
