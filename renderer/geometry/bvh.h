#pragma once
// A bounding volume hierarchy over triangles (issue 22): built on the CPU, traversed here for the
// AOVs and the tests, and uploaded as is for shaders/reference/scene_rays.glsl, whose traversal is
// the GLSL twin of TriangleBvh::closestHit / anyHit (same node layout, same triangle test).
//
// Nodes are flattened depth first: an interior node's left child is the next node, its right child
// is at `rightOrFirst`; a leaf holds `count` (> 0) triangles from `rightOrFirst` in triangles().

#include <glm/glm.hpp>

#include <atomic>
#include <cstdint>
#include <optional>
#include <vector>

namespace lookbench {

struct BvhTriangle {
    glm::vec3 a{0.0f}, b{0.0f}, c{0.0f};
};

struct BvhNode {
    glm::vec3 boundsMin{0.0f};
    std::uint32_t rightOrFirst = 0;
    glm::vec3 boundsMax{0.0f};
    std::uint32_t count = 0; // 0: interior node
};
static_assert(sizeof(BvhNode) == 32); // two vec4 per node on the GPU

struct TriangleHit {
    float t = 0.0f;
    std::uint32_t triangle = 0; // index into the triangles the BVH was built from (not the reordered ones)
    float u = 0.0f, v = 0.0f;   // barycentrics of b and c
};

// Moeller-Trumbore; a hit needs tMin < t < tMax. Both faces count. C++ twin of
// intersectTriangle() in scene_rays.glsl.
std::optional<TriangleHit> intersectTriangle(const BvhTriangle& tri, const glm::vec3& origin, const glm::vec3& direction,
                                             float tMin, float tMax);
// Every triangle tested: what the BVH must agree with.
std::optional<TriangleHit> bruteForceClosestHit(const std::vector<BvhTriangle>& triangles, const glm::vec3& origin,
                                                const glm::vec3& direction, float tMin, float tMax);

class TriangleBvh {
public:
    // Leaves of at most this many triangles.
    static constexpr int kLeafSize = 4;
    // The deepest a traversal stack gets (scene_rays.glsl's stack is this size).
    static constexpr int kMaxDepth = 48;

    TriangleBvh() = default;
    // `cancel` (may be null), once set, stops the build at its next node and leaves the BVH empty.
    explicit TriangleBvh(const std::vector<BvhTriangle>& triangles, const std::atomic<bool>* cancel = nullptr);

    std::optional<TriangleHit> closestHit(const glm::vec3& origin, const glm::vec3& direction, float tMin,
                                          float tMax) const;
    bool anyHit(const glm::vec3& origin, const glm::vec3& direction, float tMin, float tMax) const;

    bool empty() const { return m_triangles.empty(); }
    const std::vector<BvhNode>& nodes() const { return m_nodes; }
    // In leaf order; originalIndex()[i] is the input index of triangles()[i].
    const std::vector<BvhTriangle>& triangles() const { return m_triangles; }
    const std::vector<std::uint32_t>& originalIndex() const { return m_original; }
    int depth() const { return m_depth; }

private:
    template <bool AnyHit>
    std::optional<TriangleHit> traverse(const glm::vec3& origin, const glm::vec3& direction, float tMin,
                                        float tMax) const;

    std::vector<BvhNode> m_nodes;
    std::vector<BvhTriangle> m_triangles;
    std::vector<std::uint32_t> m_original;
    int m_depth = 0;
};

// The slab test of the traversal (C++ twin of rayHitsBox() in scene_rays.glsl): whether the ray's
// [tMin, tMax] overlaps the box. inverseDirection from safeInverse().
bool rayHitsBox(const glm::vec3& boxMin, const glm::vec3& boxMax, const glm::vec3& origin,
                const glm::vec3& inverseDirection, float tMin, float tMax);
// 1 / d per component, with 0 replaced by +-1e30 so the slab products stay finite (no 0 * inf).
glm::vec3 safeInverse(const glm::vec3& d);

} // namespace lookbench
