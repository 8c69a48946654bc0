#include "material/procedural/noise.h"

#include <cmath>

namespace lookbench::procedural {

std::uint32_t hash32(std::uint32_t x)
{
    x ^= x >> 16;
    x *= 0x7feb352dU;
    x ^= x >> 15;
    x *= 0x846ca68bU;
    x ^= x >> 16;
    return x;
}

namespace {
int wrap(int i, int period)
{
    const int m = i % period;
    return m < 0 ? m + period : m;
}

// Quintic fade (Perlin 2002): C2-continuous, so normals derived from the height have no creases.
float fade(float t)
{
    return t * t * t * (t * (t * 6.0f - 15.0f) + 10.0f);
}
} // namespace

std::uint32_t hashCell(int x, int y, glm::ivec2 period, std::uint32_t seed)
{
    const auto wx = std::uint32_t(wrap(x, period.x));
    const auto wy = std::uint32_t(wrap(y, period.y));
    return hash32(wx + hash32(wy + hash32(seed)));
}

float hashToUnit(std::uint32_t h)
{
    return float(h >> 8) * (1.0f / 16777216.0f); // 24 bits: exact in a float
}

float valueNoise(glm::vec2 p, glm::ivec2 period, std::uint32_t seed)
{
    const glm::vec2 i = glm::floor(p);
    const glm::vec2 f = p - i;
    const int x = int(i.x), y = int(i.y);
    const float a = hashToUnit(hashCell(x, y, period, seed));
    const float b = hashToUnit(hashCell(x + 1, y, period, seed));
    const float c = hashToUnit(hashCell(x, y + 1, period, seed));
    const float d = hashToUnit(hashCell(x + 1, y + 1, period, seed));
    const float u = fade(f.x), v = fade(f.y);
    return glm::mix(glm::mix(a, b, u), glm::mix(c, d, u), v);
}

namespace {
float gradientDot(int x, int y, glm::ivec2 period, std::uint32_t seed, glm::vec2 offset)
{
    const float angle = hashToUnit(hashCell(x, y, period, seed)) * 6.28318530718f;
    return std::cos(angle) * offset.x + std::sin(angle) * offset.y;
}
} // namespace

float gradientNoise(glm::vec2 p, glm::ivec2 period, std::uint32_t seed)
{
    const glm::vec2 i = glm::floor(p);
    const glm::vec2 f = p - i;
    const int x = int(i.x), y = int(i.y);
    const float a = gradientDot(x, y, period, seed, f);
    const float b = gradientDot(x + 1, y, period, seed, f - glm::vec2(1, 0));
    const float c = gradientDot(x, y + 1, period, seed, f - glm::vec2(0, 1));
    const float d = gradientDot(x + 1, y + 1, period, seed, f - glm::vec2(1, 1));
    const float u = fade(f.x), v = fade(f.y);
    // Unit gradients give at most sqrt(2)/2 in magnitude; scale to about [-1, 1].
    return 1.41421356f * glm::mix(glm::mix(a, b, u), glm::mix(c, d, u), v);
}

float fbm(glm::vec2 p, glm::ivec2 period, int octaves, std::uint32_t seed, float gain)
{
    float sum = 0.0f, amplitude = 1.0f, norm = 0.0f;
    for (int o = 0; o < octaves; ++o) {
        sum += amplitude * gradientNoise(p, period, seed + std::uint32_t(o) * 0x9e3779b9U);
        norm += amplitude;
        amplitude *= gain;
        p *= 2.0f;
        period *= 2;
    }
    return sum / norm;
}

VoronoiSample voronoi(glm::vec2 p, glm::ivec2 period, std::uint32_t seed, float jitter)
{
    const glm::vec2 i = glm::floor(p);
    const int cx = int(i.x), cy = int(i.y);
    VoronoiSample s;
    s.f1 = s.f2 = 1e9f;
    for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
            const std::uint32_t h = hashCell(cx + dx, cy + dy, period, seed);
            const glm::vec2 point = glm::vec2(float(cx + dx), float(cy + dy)) + 0.5f +
                                    jitter * (glm::vec2(hashToUnit(h), hashToUnit(hash32(h))) - 0.5f);
            const glm::vec2 d = point - p;
            const float dist = glm::length(d);
            if (dist < s.f1) {
                s.f2 = s.f1;
                s.f1 = dist;
                s.cellId = h;
                s.toNearest = d;
            } else if (dist < s.f2) {
                s.f2 = dist;
            }
        }
    return s;
}

} // namespace lookbench::procedural
