#include "geometry/normals.h"

#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <cmath>

namespace lookbench {

namespace {

// Angle between two edge vectors; atan2 of |cross| and dot stays accurate for very small and very
// large angles, where acos(dot) loses all precision.
float cornerAngle(const glm::vec3& a, const glm::vec3& b)
{
    return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

} // namespace

void computeVertexNormals(MeshData& mesh)
{
    if (mesh.mode != PrimitiveMode::Triangles)
        return;
    std::vector<glm::vec3> sums(mesh.vertices.size(), glm::vec3(0.0f));
    const size_t triangleCount = mesh.indices.size() / 3;
    for (size_t t = 0; t < triangleCount; ++t) {
        const std::uint32_t i[3] = {mesh.indices[3 * t], mesh.indices[3 * t + 1], mesh.indices[3 * t + 2]};
        const glm::vec3 p[3] = {mesh.vertices[i[0]].position, mesh.vertices[i[1]].position,
                                mesh.vertices[i[2]].position};
        // |cross| is twice the area, so the unnormalised face normal carries the area weight.
        const glm::vec3 areaNormal = glm::cross(p[1] - p[0], p[2] - p[0]);
        if (!(glm::dot(areaNormal, areaNormal) > 0.0f))
            continue; // zero area (or NaN): contributes no direction
        for (int k = 0; k < 3; ++k) {
            const glm::vec3 e1 = p[(k + 1) % 3] - p[k];
            const glm::vec3 e2 = p[(k + 2) % 3] - p[k];
            sums[i[k]] += areaNormal * cornerAngle(e1, e2);
        }
    }
    for (size_t v = 0; v < sums.size(); ++v) {
        // Dividing by the largest component first keeps the squared length from overflowing for
        // huge coordinates (area * angle grows with the square of the scale).
        const glm::vec3 a = glm::abs(sums[v]);
        const float largest = std::max(a.x, std::max(a.y, a.z));
        const glm::vec3 scaled = sums[v] / largest;
        const float len2 = glm::dot(scaled, scaled);
        mesh.vertices[v].normal = (largest > 0.0f && std::isfinite(largest) && std::isfinite(len2))
                                      ? scaled / std::sqrt(len2)
                                      : glm::vec3(0.0f, 1.0f, 0.0f);
    }
}

} // namespace lookbench
