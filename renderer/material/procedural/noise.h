#pragma once
// Deterministic, tileable 2D noise for the preset texture generators. Every function takes a lattice
// `period` (in cells): the pattern repeats exactly every `period` units, so a texture sampled over
// p = uv * period tiles seamlessly on the preview plane. Same inputs, same bits, on every machine
// (integer hashing only; no std::rand, no platform-dependent distributions).

#include <glm/glm.hpp>

#include <cstdint>

namespace lookbench::procedural {

// 32-bit integer hash (lowbias32, Chris Wellons), good avalanche for lattice hashing.
std::uint32_t hash32(std::uint32_t x);
// Hash of a lattice point (wrapped into [0, period)) and a seed.
std::uint32_t hashCell(int x, int y, glm::ivec2 period, std::uint32_t seed);
// A hash mapped to [0, 1).
float hashToUnit(std::uint32_t h);

// Value noise in [0, 1]: random values at lattice points, quintic-smoothed bilinear interpolation.
float valueNoise(glm::vec2 p, glm::ivec2 period, std::uint32_t seed);

// Gradient (Perlin-style) noise, roughly in [-1, 1], 0 at lattice points.
float gradientNoise(glm::vec2 p, glm::ivec2 period, std::uint32_t seed);

// Fractal sum of gradient noise: octave i has frequency 2^i (period doubles, so it still tiles) and
// amplitude gain^i. Normalised by the amplitude sum, so roughly in [-1, 1].
float fbm(glm::vec2 p, glm::ivec2 period, int octaves, std::uint32_t seed, float gain = 0.5f);

// Cellular (Worley) noise with one jittered feature point per cell.
struct VoronoiSample {
    float f1 = 0.0f;            // distance to the nearest feature point (cell units)
    float f2 = 0.0f;            // distance to the second nearest
    std::uint32_t cellId = 0;   // hash of the nearest point's cell, stable per cell
    glm::vec2 toNearest{0.0f};  // vector from p to the nearest feature point
};
VoronoiSample voronoi(glm::vec2 p, glm::ivec2 period, std::uint32_t seed, float jitter = 0.9f);

} // namespace lookbench::procedural
