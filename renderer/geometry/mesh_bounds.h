#pragma once
// What culling and the coverage rectangle know of a mesh: its box and the smallest sphere about the
// box centre holding every vertex (radius 1 for a unit UV sphere, whose box's half diagonal is 1.73).

#include "geometry/mesh_data.h"

#include <glm/glm.hpp>

namespace lookbench {

struct MeshBounds {
    glm::vec3 boxMin{0.0f};
    glm::vec3 boxMax{0.0f};
    glm::vec3 sphereCentre{0.0f};
    float sphereRadius = 0.0f;
    bool hasTangents = false; // the mesh carries vertex tangents (a permutation bit of its draws)
};

// From the vertices themselves, not MeshData's bounds (which a hand-built mesh may leave at 0):
// frustum culling trusts these, and a wrong box would make a visible draw vanish.
MeshBounds meshBounds(const MeshData& mesh);

} // namespace lookbench
