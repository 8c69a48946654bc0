#include "render/gpu_mesh.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace lookbench {
namespace {
GLenum glMode(PrimitiveMode mode)
{
    switch (mode) {
    case PrimitiveMode::Lines: return GL_LINES;
    case PrimitiveMode::Points: return GL_POINTS;
    case PrimitiveMode::Triangles: break;
    }
    return GL_TRIANGLES;
}
} // namespace

GpuMesh::GpuMesh(const MeshData& mesh)
    : m_vao(gl::createVertexArray()), m_vertices(gl::createBuffer()), m_indices(gl::createBuffer()),
      m_indexCount(GLsizei(mesh.indices.size())), m_mode(glMode(mesh.mode)),
      m_vertexBytes(mesh.vertices.size() * sizeof(Vertex)),
      m_indexBytes(mesh.indices.size() * sizeof(std::uint32_t)), m_bounds(meshBounds(mesh))
{
    // Immutable storage: meshes never change after upload, a new mesh is a new GpuMesh.
    glNamedBufferStorage(m_vertices.id(), GLsizeiptr(std::max<std::size_t>(m_vertexBytes, 1)),
                         mesh.vertices.empty() ? nullptr : mesh.vertices.data(), 0);
    glNamedBufferStorage(m_indices.id(), GLsizeiptr(std::max<std::size_t>(m_indexBytes, 1)),
                         mesh.indices.empty() ? nullptr : mesh.indices.data(), 0);
    const GLuint vao = m_vao.id();
    glVertexArrayVertexBuffer(vao, 0, m_vertices.id(), 0, sizeof(Vertex));
    glVertexArrayElementBuffer(vao, m_indices.id());
    struct Attribute {
        GLuint location;
        GLint size;
        std::size_t offset;
    };
    const Attribute attributes[] = {{0, 3, offsetof(Vertex, position)},
                                    {1, 3, offsetof(Vertex, normal)},
                                    {2, 4, offsetof(Vertex, tangent)},
                                    {3, 2, offsetof(Vertex, uv0)},
                                    {4, 2, offsetof(Vertex, uv1)}};
    for (const auto& a : attributes) {
        glEnableVertexArrayAttrib(vao, a.location);
        glVertexArrayAttribFormat(vao, a.location, a.size, GL_FLOAT, GL_FALSE, GLuint(a.offset));
        glVertexArrayAttribBinding(vao, a.location, 0);
    }
}

void GpuMesh::draw() const
{
    if (m_indexCount == 0)
        return;
    glBindVertexArray(m_vao.id());
    glDrawElements(m_mode, m_indexCount, GL_UNSIGNED_INT, nullptr);
}

} // namespace lookbench
