#include "geometry/tangents.h"

#include <cmath>
#include <cstring>
#include <unordered_map>

namespace lookbench {

glm::vec3 anyPerpendicular(const glm::vec3& n)
{
    const float sign = std::copysign(1.0f, n.z);
    const float a = -1.0f / (sign + n.z);
    const float b = n.x * n.y * a;
    return glm::vec3(1.0f + sign * n.x * n.x * a, sign * b, -sign * n.x);
}

namespace {

bool finite(const glm::vec3& v)
{
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// Normalises v, or returns zero when v has no usable length.
glm::vec3 normalizeOrZero(const glm::vec3& v)
{
    const float len2 = glm::dot(v, v);
    if (!(len2 > 1e-30f) || !std::isfinite(len2))
        return glm::vec3(0.0f);
    return v / std::sqrt(len2);
}

// MikkTSpace pools corners by vertex *value*, so duplicated vertices (common in exported files) get
// the same frame. Key: the exact bits of position, normal and UV, with -0 folded onto +0.
struct WeldKey {
    float v[8];
    bool operator==(const WeldKey& o) const { return std::memcmp(v, o.v, sizeof v) == 0; }
};
struct WeldKeyHash {
    size_t operator()(const WeldKey& k) const
    {
        std::uint32_t bits[8];
        std::memcpy(bits, k.v, sizeof bits);
        std::uint64_t h = 1469598103934665603ull; // FNV-1a over the 32-bit words
        for (std::uint32_t b : bits)
            h = (h ^ b) * 1099511628211ull;
        return size_t(h);
    }
};

std::vector<std::uint32_t> weldGroups(const MeshData& mesh, int uvSet)
{
    std::vector<std::uint32_t> group(mesh.vertices.size());
    std::unordered_map<WeldKey, std::uint32_t, WeldKeyHash> first;
    first.reserve(mesh.vertices.size());
    for (size_t i = 0; i < mesh.vertices.size(); ++i) {
        const Vertex& v = mesh.vertices[i];
        const glm::vec2 uv = uvSet == 1 ? v.uv1 : v.uv0;
        WeldKey key{{v.position.x, v.position.y, v.position.z, v.normal.x, v.normal.y, v.normal.z, uv.x, uv.y}};
        for (float& f : key.v)
            f += 0.0f; // -0 + 0 == +0
        group[i] = first.try_emplace(key, std::uint32_t(i)).first->second;
    }
    return group;
}

glm::vec3 usableNormal(const glm::vec3& n)
{
    const glm::vec3 u = normalizeOrZero(n);
    return u == glm::vec3(0.0f) ? glm::vec3(0.0f, 1.0f, 0.0f) : u;
}

} // namespace

TangentStats generateTangents(MeshData& mesh, int uvSet)
{
    TangentStats stats;
    if (mesh.mode != PrimitiveMode::Triangles)
        return stats;
    const size_t vertexCount = mesh.vertices.size();
    const size_t triangleCount = mesh.indices.size() / 3;
    const std::vector<std::uint32_t> group = weldGroups(mesh, uvSet);

    // Pools indexed by 2 * group + orientation (1: orientation preserving, after flipping v).
    std::vector<glm::vec3> pool(2 * vertexCount, glm::vec3(0.0f));
    std::vector<float> poolWeight(2 * vertexCount, 0.0f);
    // Per triangle: 1 or 0 for its orientation, -1 when it has no usable UV derivative.
    std::vector<signed char> orientation(triangleCount, -1);

    for (size_t t = 0; t < triangleCount; ++t) {
        const std::uint32_t* idx = &mesh.indices[3 * t];
        if (idx[0] >= vertexCount || idx[1] >= vertexCount || idx[2] >= vertexCount)
            continue; // callers validate; never read out of bounds regardless
        const Vertex* v[3] = {&mesh.vertices[idx[0]], &mesh.vertices[idx[1]], &mesh.vertices[idx[2]]};
        // glTF's v runs down the image; MikkTSpace (and Blender, which writes most glTF tangents)
        // expects it up, so work with (u, -v). Only differences matter, so -v serves as 1 - v.
        glm::vec2 st[3];
        for (int k = 0; k < 3; ++k) {
            const glm::vec2 uv = uvSet == 1 ? v[k]->uv1 : v[k]->uv0;
            st[k] = glm::vec2(uv.x, -uv.y);
        }
        const glm::vec3 d1 = v[1]->position - v[0]->position;
        const glm::vec3 d2 = v[2]->position - v[0]->position;
        const glm::vec2 s1 = st[1] - st[0];
        const glm::vec2 s2 = st[2] - st[0];
        const float signedAreaSt2 = s1.x * s2.y - s1.y * s2.x;
        // dP/du up to the factor signedAreaSt2, whose sign is folded back in below.
        const glm::vec3 os = d1 * s2.y - d2 * s1.y;
        const glm::vec3 faceTangent = normalizeOrZero(signedAreaSt2 > 0.0f ? os : -os);
        const bool zeroArea = !(glm::dot(glm::cross(d1, d2), glm::cross(d1, d2)) > 0.0f);
        if (signedAreaSt2 == 0.0f || !std::isfinite(signedAreaSt2) || zeroArea ||
            faceTangent == glm::vec3(0.0f)) {
            ++stats.degenerateTriangles;
            continue;
        }
        const int orient = signedAreaSt2 > 0.0f ? 1 : 0;
        orientation[t] = static_cast<signed char>(orient);
        for (int k = 0; k < 3; ++k) {
            const glm::vec3 n = usableNormal(v[k]->normal);
            auto project = [&](const glm::vec3& x) { return normalizeOrZero(x - n * glm::dot(n, x)); };
            const glm::vec3 e1 = project(v[(k + 1) % 3]->position - v[k]->position);
            const glm::vec3 e2 = project(v[(k + 2) % 3]->position - v[k]->position);
            const float angle = std::acos(glm::clamp(glm::dot(e1, e2), -1.0f, 1.0f));
            const glm::vec3 tangent = project(faceTangent);
            const size_t slot = 2 * size_t(group[idx[k]]) + size_t(orient);
            pool[slot] += angle * tangent;
            poolWeight[slot] += angle;
        }
    }

    // Output vertex for (input vertex, orientation); the first orientation seen keeps the vertex.
    std::vector<std::int64_t> outputOf(2 * vertexCount, -1);
    std::vector<bool> used(vertexCount, false);
    std::vector<std::uint32_t> newIndices(mesh.indices.size());
    const size_t originalIndexCount = triangleCount * 3;
    for (size_t c = 0; c < originalIndexCount; ++c) {
        const std::uint32_t vi = mesh.indices[c];
        if (vi >= vertexCount) {
            newIndices[c] = vi;
            continue;
        }
        int orient = orientation[c / 3];
        if (orient < 0) {
            // A degenerate triangle joins whichever pool of its vertex carries more weight.
            const size_t g = group[vi];
            orient = poolWeight[2 * g + 1] >= poolWeight[2 * g] ? 1 : 0;
        }
        std::int64_t& out = outputOf[2 * size_t(vi) + size_t(orient)];
        if (out < 0) {
            if (!used[vi]) {
                out = vi;
                used[vi] = true;
            } else {
                out = std::int64_t(mesh.vertices.size());
                mesh.vertices.push_back(mesh.vertices[vi]);
                ++stats.splitVertices;
            }
            Vertex& target = mesh.vertices[size_t(out)];
            const glm::vec3 n = usableNormal(target.normal);
            const glm::vec3& sum = pool[2 * size_t(group[vi]) + size_t(orient)];
            // Gram-Schmidt against the normal; the pool already lies in that plane, this removes the
            // rounding and guards the welded vertices whose normals differed by -0 only.
            glm::vec3 tangent = normalizeOrZero(sum - n * glm::dot(n, sum));
            if (tangent == glm::vec3(0.0f) || !finite(tangent)) {
                tangent = anyPerpendicular(n);
                ++stats.fallbackVertices;
            }
            target.tangent = glm::vec4(tangent, orient == 1 ? 1.0f : -1.0f);
        }
        newIndices[c] = std::uint32_t(out);
    }
    for (size_t c = originalIndexCount; c < mesh.indices.size(); ++c)
        newIndices[c] = mesh.indices[c];
    mesh.indices = std::move(newIndices);
    // Vertices no triangle uses still need a defined frame.
    for (size_t i = 0; i < vertexCount; ++i)
        if (!used[i])
            mesh.vertices[i].tangent = glm::vec4(anyPerpendicular(usableNormal(mesh.vertices[i].normal)), 1.0f);
    mesh.hasTangents = true;
    return stats;
}

} // namespace lookbench
