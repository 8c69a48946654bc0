#include "geometry/primitives.h"

#include "math/constants.h"

#include <algorithm>
#include <cmath>

namespace lookbench {
namespace {
void setBounds(MeshData& m)
{
    if (m.vertices.empty())
        return;
    m.boundsMin = m.boundsMax = m.vertices.front().position;
    for (const auto& v : m.vertices) {
        m.boundsMin = glm::min(m.boundsMin, v.position);
        m.boundsMax = glm::max(m.boundsMax, v.position);
    }
}
} // namespace

MeshData makeUvSphere(float radius, int segments, int rings)
{
    segments = std::max(segments, 3);
    rings = std::max(rings, 2);
    MeshData m;
    m.hasTangents = true;
    m.vertices.reserve(size_t(segments + 1) * size_t(rings + 1));
    for (int r = 0; r <= rings; ++r) {
        const float v = float(r) / float(rings);
        const float theta = float(kPi) * v; // polar angle from +Y
        const float st = std::sin(theta), ct = std::cos(theta);
        for (int s = 0; s <= segments; ++s) {
            const float u = float(s) / float(segments);
            const float phi = float(kTwoPi) * u;
            const float sp = std::sin(phi), cp = std::cos(phi);
            Vertex vert;
            vert.normal = glm::vec3(st * sp, ct, st * cp);
            vert.position = radius * vert.normal;
            // dP/dphi normalised; it stays defined at the poles, where dP/dphi itself vanishes.
            vert.tangent = glm::vec4(cp, 0.0f, -sp, 1.0f);
            vert.uv0 = vert.uv1 = glm::vec2(u, v);
            m.vertices.push_back(vert);
        }
    }
    const auto index = [&](int r, int s) { return std::uint32_t(r * (segments + 1) + s); };
    m.indices.reserve(size_t(segments) * size_t(rings) * 6);
    for (int r = 0; r < rings; ++r) {
        for (int s = 0; s < segments; ++s) {
            const auto a = index(r, s), b = index(r + 1, s), c = index(r + 1, s + 1), d = index(r, s + 1);
            // Counter-clockwise seen from outside; the degenerate pole triangles are skipped.
            if (r != 0)
                m.indices.insert(m.indices.end(), {a, b, d});
            if (r != rings - 1)
                m.indices.insert(m.indices.end(), {b, c, d});
        }
    }
    setBounds(m);
    return m;
}

MeshData makeGroundPlane(int cells, float uvRepeat)
{
    cells = std::max(cells, 1);
    MeshData m;
    m.hasTangents = true;
    for (int z = 0; z <= cells; ++z) {
        for (int x = 0; x <= cells; ++x) {
            const float fx = float(x) / float(cells), fz = float(z) / float(cells);
            Vertex v;
            v.position = glm::vec3(fx - 0.5f, 0.0f, fz - 0.5f);
            v.normal = glm::vec3(0, 1, 0);
            // cross(+Y, +X) = -Z: the image's top lies toward -Z, where v is smallest.
            v.tangent = glm::vec4(1, 0, 0, 1);
            v.uv0 = v.uv1 = glm::vec2(fx, fz) * uvRepeat;
            m.vertices.push_back(v);
        }
    }
    for (int z = 0; z < cells; ++z) {
        for (int x = 0; x < cells; ++x) {
            const auto a = std::uint32_t(z * (cells + 1) + x);
            const auto b = a + 1, c = a + std::uint32_t(cells + 1), d = c + 1;
            m.indices.insert(m.indices.end(), {a, c, b, b, c, d});
        }
    }
    setBounds(m);
    return m;
}

MeshData makeSkyboxCube()
{
    MeshData m;
    for (int i = 0; i < 8; ++i) {
        Vertex v;
        v.position = glm::vec3(i & 1 ? 1.0f : -1.0f, i & 2 ? 1.0f : -1.0f, i & 4 ? 1.0f : -1.0f);
        m.vertices.push_back(v);
    }
    // Seen from inside, so the winding is reversed relative to an outward cube.
    m.indices = {0, 1, 3, 0, 3, 2, 4, 6, 7, 4, 7, 5, 0, 4, 5, 0, 5, 1,
                 2, 3, 7, 2, 7, 6, 0, 2, 6, 0, 6, 4, 1, 5, 7, 1, 7, 3};
    setBounds(m);
    return m;
}

} // namespace lookbench
