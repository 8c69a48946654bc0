#pragma once
// One MeshData on the GPU: a VAO over one interleaved VBO and a 32-bit IBO (DSA, GL 4.5). Attribute
// locations are fixed for every program: 0 position, 1 normal, 2 tangent, 3 uv0, 4 uv1.

#include "gl/gl_objects.h"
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
    bool hasTangents() const { return m_hasTangents; }
    std::size_t vertexBytes() const { return m_vertexBytes; }
    std::size_t indexBytes() const { return m_indexBytes; }
    const glm::vec3& boundsMin() const { return m_boundsMin; }
    const glm::vec3& boundsMax() const { return m_boundsMax; }
    // The smallest sphere about the box centre that holds every vertex (radius 1 for a unit UV sphere,
    // where the box's half diagonal is 1.73): the tighter of the two bounds for round meshes.
    const glm::vec3& boundingCentre() const { return m_boundingCentre; }
    float boundingRadius() const { return m_boundingRadius; }

private:
    gl::VertexArray m_vao;
    gl::Buffer m_vertices;
    gl::Buffer m_indices;
    GLsizei m_indexCount = 0;
    GLenum m_mode = GL_TRIANGLES;
    bool m_hasTangents = false;
    std::size_t m_vertexBytes = 0;
    std::size_t m_indexBytes = 0;
    glm::vec3 m_boundsMin{0.0f};
    glm::vec3 m_boundsMax{0.0f};
    glm::vec3 m_boundingCentre{0.0f};
    float m_boundingRadius = 0.0f;
};

} // namespace lookbench
