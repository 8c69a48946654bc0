#pragma once
// CPU-side geometry as the renderer uploads it: one interleaved vertex layout for every mesh (the
// preview sphere, the ground plane and glTF primitives), so one vertex format serves all programs.

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace lookbench {

struct Vertex {
    glm::vec3 position{0.0f};
    glm::vec3 normal{0.0f, 1.0f, 0.0f};
    glm::vec4 tangent{1.0f, 0.0f, 0.0f, 1.0f}; // xyz unit tangent, w = bitangent sign (glTF)
    glm::vec2 uv0{0.0f};
    glm::vec2 uv1{0.0f};
};

enum class PrimitiveMode { Triangles, Lines, Points };

struct MeshData {
    std::vector<Vertex> vertices;
    std::vector<std::uint32_t> indices; // always indexed; strips and fans are converted to triangles
    PrimitiveMode mode = PrimitiveMode::Triangles;
    bool hasTangents = false;           // false: the shader must not use vertex tangents
    bool hasUv1 = false;
    glm::vec3 boundsMin{0.0f};
    glm::vec3 boundsMax{0.0f};
};

} // namespace lookbench
