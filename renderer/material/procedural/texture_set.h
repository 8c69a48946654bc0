#pragma once
// One generated material's maps, in memory and on disk. Rows are stored top row first (as in the
// file), so texel (x, row) has uv = ((x + 0.5) / size, (row + 0.5) / size) with v = 0 at the top.

#include <glm/glm.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace lookbench::procedural {

struct TextureSet {
    int size = 0;                    // square maps, size x size texels
    std::vector<glm::vec3> albedo;   // linear base colour (metals: F0), written sRGB-encoded
    std::vector<float> occlusion;    // [0, 1], ORM red
    std::vector<float> roughness;    // perceptual, [0, 1], ORM green
    std::vector<float> metallic;     // [0, 1], ORM blue
    std::vector<float> height;       // [0, 1], 1 = highest
    float depth = 0.0f;              // UV units between height 1 and height 0 (the preset's parallaxScale)

    explicit TextureSet(int n = 0)
        : size(n), albedo(size_t(n) * size_t(n)), occlusion(size_t(n) * size_t(n), 1.0f),
          roughness(size_t(n) * size_t(n), 0.5f), metallic(size_t(n) * size_t(n), 0.0f),
          height(size_t(n) * size_t(n), 1.0f)
    {
    }
    size_t index(int x, int row) const { return size_t(row) * size_t(size) + size_t(x); }
};

// Tangent-space unit normals (OpenGL convention: +Y points toward the image's top) of the surface
// z = depth * height(u, v), by central differences with wrap-around so the map tiles.
std::vector<glm::vec3> normalsFromHeight(const std::vector<float>& height, int size, float depth);

// The file names writeTextureSet() uses, relative to its folder.
inline constexpr const char* kAlbedoFile = "albedo.png";
inline constexpr const char* kOrmFile = "orm.png";
inline constexpr const char* kNormalFile = "normal.png";
inline constexpr const char* kHeightFile = "height.png";

// Writes albedo.png (8-bit sRGB), orm.png and normal.png (8-bit, raw data) and height.png (16-bit grey)
// into `folder` (created if needed), each atomically. Returns "" or "<file>: <reason>".
std::string writeTextureSet(const TextureSet& set, const std::filesystem::path& folder);

// IEC 61966-2-1 sRGB encoding of a linear value in [0, 1].
float encodeSrgb(float linear);

} // namespace lookbench::procedural
