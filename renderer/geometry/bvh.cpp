#include "geometry/bvh.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace lookbench {
namespace {

struct Box {
    glm::vec3 lo{std::numeric_limits<float>::max()};
    glm::vec3 hi{-std::numeric_limits<float>::max()};
    void add(const glm::vec3& p)
    {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
};

// Boxes grow by a relative margin so that a triangle lying in a box face (a flat box) is never
// rejected by the rounding of the slab test before its own test runs: the BVH must agree with the
// brute force exactly on hit or miss.
void pad(Box& b)
{
    const glm::vec3 magnitude = glm::max(glm::abs(b.lo), glm::abs(b.hi));
    const float m = std::max({magnitude.x, magnitude.y, magnitude.z, 1e-3f});
    b.lo -= glm::vec3(m * 1e-5f);
    b.hi += glm::vec3(m * 1e-5f);
}

} // namespace

std::optional<TriangleHit> intersectTriangle(const BvhTriangle& tri, const glm::vec3& origin, const glm::vec3& direction,
                                             float tMin, float tMax)
{
    const glm::vec3 e1 = tri.b - tri.a, e2 = tri.c - tri.a;
    const glm::vec3 p = glm::cross(direction, e2);
    const float det = glm::dot(e1, p);
    if (std::abs(det) < 1e-20f)
        return std::nullopt; // parallel to the plane (or a degenerate triangle)
    const float invDet = 1.0f / det;
    const glm::vec3 s = origin - tri.a;
    const float u = glm::dot(s, p) * invDet;
    if (u < 0.0f || u > 1.0f)
        return std::nullopt;
    const glm::vec3 q = glm::cross(s, e1);
    const float v = glm::dot(direction, q) * invDet;
    if (v < 0.0f || u + v > 1.0f)
        return std::nullopt;
    const float t = glm::dot(e2, q) * invDet;
    if (!(t > tMin && t < tMax))
        return std::nullopt;
    return TriangleHit{t, 0u, u, v};
}

std::optional<TriangleHit> bruteForceClosestHit(const std::vector<BvhTriangle>& triangles, const glm::vec3& origin,
                                                const glm::vec3& direction, float tMin, float tMax)
{
    std::optional<TriangleHit> best;
    for (std::size_t i = 0; i < triangles.size(); ++i)
        if (auto h = intersectTriangle(triangles[i], origin, direction, tMin, best ? best->t : tMax)) {
            h->triangle = std::uint32_t(i);
            best = h;
        }
    return best;
}

glm::vec3 safeInverse(const glm::vec3& d)
{
    glm::vec3 inv;
    for (int i = 0; i < 3; ++i)
        inv[i] = std::abs(d[i]) > 1e-30f ? 1.0f / d[i] : std::copysign(1e30f, d[i]);
    return inv;
}

bool rayHitsBox(const glm::vec3& boxMin, const glm::vec3& boxMax, const glm::vec3& origin,
                const glm::vec3& inverseDirection, float tMin, float tMax)
{
    const glm::vec3 t0 = (boxMin - origin) * inverseDirection, t1 = (boxMax - origin) * inverseDirection;
    const glm::vec3 tNear = glm::min(t0, t1), tFar = glm::max(t0, t1);
    const float enter = std::max({tNear.x, tNear.y, tNear.z, tMin});
    const float leave = std::min({tFar.x, tFar.y, tFar.z, tMax});
    return enter <= leave;
}

TriangleBvh::TriangleBvh(const std::vector<BvhTriangle>& triangles, const std::atomic<bool>* cancel)
{
    if (triangles.empty())
        return;
    const std::size_t n = triangles.size();
    std::vector<glm::vec3> centroid(n);
    for (std::size_t i = 0; i < n; ++i)
        centroid[i] = (triangles[i].a + triangles[i].b + triangles[i].c) / 3.0f;
    m_original.resize(n);
    std::iota(m_original.begin(), m_original.end(), 0u);
    m_nodes.reserve(2 * n / kLeafSize + 1);

    // Depth first (left child next in memory): each node splits at the median centroid along its
    // centroids' longest axis. The recursion is at most kMaxDepth deep.
    bool cancelled = false;
    const auto build = [&](const auto& self, std::uint32_t begin, std::uint32_t end, int depth) -> void {
        if (cancelled || (cancel && cancel->load(std::memory_order_relaxed))) {
            cancelled = true;
            return;
        }
        m_depth = std::max(m_depth, depth);
        const std::uint32_t index = std::uint32_t(m_nodes.size());
        m_nodes.emplace_back();
        Box bounds, centres;
        for (std::uint32_t i = begin; i < end; ++i) {
            const BvhTriangle& t = triangles[m_original[i]];
            bounds.add(t.a);
            bounds.add(t.b);
            bounds.add(t.c);
            centres.add(centroid[m_original[i]]);
        }
        pad(bounds);
        m_nodes[index].boundsMin = bounds.lo;
        m_nodes[index].boundsMax = bounds.hi;
        const std::uint32_t count = end - begin;
        const glm::vec3 extent = centres.hi - centres.lo;
        if (count <= std::uint32_t(kLeafSize) || depth >= kMaxDepth || std::max({extent.x, extent.y, extent.z}) <= 0.0f) {
            m_nodes[index].rightOrFirst = begin;
            m_nodes[index].count = count;
            return;
        }
        const int axis = extent.x >= extent.y && extent.x >= extent.z ? 0 : (extent.y >= extent.z ? 1 : 2);
        const std::uint32_t mid = begin + count / 2;
        std::nth_element(m_original.begin() + begin, m_original.begin() + mid, m_original.begin() + end,
                         [&](std::uint32_t x, std::uint32_t y) { return centroid[x][axis] < centroid[y][axis]; });
        self(self, begin, mid, depth + 1);
        m_nodes[index].rightOrFirst = std::uint32_t(m_nodes.size());
        m_nodes[index].count = 0;
        self(self, mid, end, depth + 1);
    };
    build(build, 0u, std::uint32_t(n), 1);
    if (cancelled) {
        *this = TriangleBvh();
        return;
    }
    m_triangles.reserve(n);
    for (std::uint32_t i : m_original)
        m_triangles.push_back(triangles[i]);
}

template <bool AnyHit>
std::optional<TriangleHit> TriangleBvh::traverse(const glm::vec3& origin, const glm::vec3& direction, float tMin,
                                                 float tMax) const
{
    if (m_nodes.empty())
        return std::nullopt;
    const glm::vec3 inv = safeInverse(direction);
    std::optional<TriangleHit> best;
    std::uint32_t stack[kMaxDepth + 1];
    int top = 0;
    stack[top++] = 0u;
    while (top > 0) {
        const BvhNode& node = m_nodes[stack[--top]];
        const float limit = best ? best->t : tMax;
        if (!rayHitsBox(node.boundsMin, node.boundsMax, origin, inv, tMin, limit))
            continue;
        if (node.count == 0) {
            const std::uint32_t self = std::uint32_t(&node - m_nodes.data());
            stack[top++] = node.rightOrFirst;
            stack[top++] = self + 1;
            continue;
        }
        for (std::uint32_t i = node.rightOrFirst; i < node.rightOrFirst + node.count; ++i)
            if (auto h = intersectTriangle(m_triangles[i], origin, direction, tMin, best ? best->t : tMax)) {
                h->triangle = m_original[i];
                best = h;
                if constexpr (AnyHit)
                    return best;
            }
    }
    return best;
}

std::optional<TriangleHit> TriangleBvh::closestHit(const glm::vec3& origin, const glm::vec3& direction, float tMin,
                                                   float tMax) const
{
    return traverse<false>(origin, direction, tMin, tMax);
}

bool TriangleBvh::anyHit(const glm::vec3& origin, const glm::vec3& direction, float tMin, float tMax) const
{
    return traverse<true>(origin, direction, tMin, tMax).has_value();
}

} // namespace lookbench
