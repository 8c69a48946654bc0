#include "geometry/mesh_bounds.h"

#include <algorithm>
#include <cmath>

namespace lookbench {

MeshBounds meshBounds(const MeshData& mesh)
{
    MeshBounds b;
    b.hasTangents = mesh.hasTangents;
    if (mesh.vertices.empty())
        return b;
    b.boxMin = b.boxMax = mesh.vertices.front().position;
    for (const Vertex& v : mesh.vertices) {
        b.boxMin = glm::min(b.boxMin, v.position);
        b.boxMax = glm::max(b.boxMax, v.position);
    }
    b.sphereCentre = 0.5f * (b.boxMin + b.boxMax);
    float radiusSquared = 0.0f;
    for (const Vertex& v : mesh.vertices) {
        const glm::vec3 d = v.position - b.sphereCentre;
        radiusSquared = std::max(radiusSquared, glm::dot(d, d));
    }
    b.sphereRadius = std::sqrt(radiusSquared);
    return b;
}

} // namespace lookbench
