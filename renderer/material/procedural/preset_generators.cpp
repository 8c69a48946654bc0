#include "material/procedural/preset_generators.h"

#include "material/procedural/noise.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <utility>

// Albedo values are linear and kept in measured ranges (dielectrics roughly 0.03 to 0.8; metals use
// their F0 as base colour, e.g. gold (1.0, 0.766, 0.336), copper (0.955, 0.638, 0.538), aluminium
// (0.913, 0.922, 0.924), from the usual measured-IOR tables).

namespace lookbench::procedural {
namespace {

using glm::ivec2;
using glm::smoothstep;
using glm::vec2;
using glm::vec3;
constexpr float kTwoPi = 6.28318530718f;

struct Texel {
    vec2 uv;
    size_t i;
};

template <typename F>
void forEachTexel(TextureSet& t, F&& f)
{
    for (int row = 0; row < t.size; ++row)
        for (int x = 0; x < t.size; ++x)
            f(Texel{vec2((float(x) + 0.5f) / float(t.size), (float(row) + 0.5f) / float(t.size)), t.index(x, row)});
}

float unit(std::uint32_t h, std::uint32_t salt = 0)
{
    return hashToUnit(hash32(h + salt * 0x9e3779b9U));
}

float sat(float v)
{
    return glm::clamp(v, 0.0f, 1.0f);
}

void concrete(TextureSet& t)
{
    t.depth = 0.01f;
    forEachTexel(t, [&](Texel p) {
        const float base = fbm(p.uv * 8.0f, ivec2(8), 5, 1);
        const float large = fbm(p.uv * 3.0f, ivec2(3), 3, 2);
        const VoronoiSample v = voronoi(p.uv * 48.0f, ivec2(48), 3);
        const float pore = unit(v.cellId) < 0.35f ? 1.0f - smoothstep(0.05f, 0.16f, v.f1) : 0.0f;
        t.height[p.i] = sat(0.62f + 0.15f * base + 0.06f * large - 0.45f * pore);
        const float g = 0.46f + 0.05f * large + 0.03f * base - 0.12f * pore;
        t.albedo[p.i] = vec3(g, g * 0.98f, g * 0.94f);
        t.roughness[p.i] = sat(0.88f + 0.06f * base);
        t.occlusion[p.i] = 1.0f - 0.5f * pore;
    });
}

void sandDunes(TextureSet& t)
{
    t.depth = 0.03f;
    forEachTexel(t, [&](Texel p) {
        const float warp = fbm(p.uv * 4.0f, ivec2(4), 3, 11);
        const float dune = fbm(p.uv * 2.0f, ivec2(2), 2, 13);
        // Wind ripples: a gentle windward slope, a steep lee face; integer frequency so they tile.
        const float r = glm::fract(p.uv.y * 12.0f + 1.5f * warp);
        const float shape = r < 0.75f ? smoothstep(0.0f, 0.75f, r) : 1.0f - smoothstep(0.75f, 1.0f, r);
        const float grain = valueNoise(p.uv * 256.0f, ivec2(256), 12);
        t.height[p.i] = sat(0.2f + 0.55f * shape + 0.15f * dune + 0.06f * (grain - 0.5f));
        t.albedo[p.i] = vec3(0.50f, 0.38f, 0.24f) * (0.88f + 0.16f * grain + 0.06f * shape);
        t.roughness[p.i] = sat(0.93f - 0.06f * grain);
        t.occlusion[p.i] = 0.8f + 0.2f * shape;
    });
}

void bricks(TextureSet& t)
{
    t.depth = 0.025f;
    constexpr int kColumns = 4, kRows = 8; // brick 0.25 x 0.125 of the tile
    forEachTexel(t, [&](Texel p) {
        vec2 q = p.uv * vec2(kColumns, kRows);
        const int row = int(q.y);
        if (row % 2 == 1)
            q.x += 0.5f; // running bond
        const vec2 f = glm::fract(q);
        const std::uint32_t id = hashCell(int(q.x), row, ivec2(kColumns, kRows), 5);
        const float edge = std::min(std::min(f.x, 1.0f - f.x) / kColumns, std::min(f.y, 1.0f - f.y) / kRows);
        const float brick = smoothstep(0.004f, 0.009f, edge); // 0 in mortar, rounded arris
        const float noise = fbm(p.uv * 16.0f, ivec2(16), 4, 6);
        const float chips = valueNoise(p.uv * 128.0f, ivec2(128), 7);
        const vec3 brickColour = glm::mix(vec3(0.32f, 0.09f, 0.05f), vec3(0.24f, 0.13f, 0.08f), unit(id, 1)) *
                                 (0.75f + 0.45f * unit(id, 2)) * (0.92f + 0.16f * chips);
        const vec3 mortar = vec3(0.42f, 0.40f, 0.37f) * (0.9f + 0.1f * noise);
        t.albedo[p.i] = glm::mix(mortar, brickColour, brick);
        t.height[p.i] = sat(0.25f + 0.05f * noise + brick * (0.68f + 0.04f * noise - 0.05f * chips));
        t.roughness[p.i] = glm::mix(0.95f, sat(0.8f + 0.08f * noise), brick);
        t.occlusion[p.i] = glm::mix(0.55f, 1.0f, smoothstep(0.0f, 0.02f, edge));
    });
}

void cobblestone(TextureSet& t)
{
    t.depth = 0.05f;
    forEachTexel(t, [&](Texel p) {
        const VoronoiSample v = voronoi(p.uv * 7.0f, ivec2(7), 21, 0.8f);
        const float edge = v.f2 - v.f1; // 0 on the border between two stones
        const float dome = std::sqrt(smoothstep(0.04f, 0.5f, edge));
        const float noise = fbm(p.uv * 24.0f, ivec2(24), 4, 22);
        const float stone = smoothstep(0.03f, 0.08f, edge);
        t.height[p.i] = sat(0.08f + 0.02f * noise + stone * (0.6f + 0.25f * unit(v.cellId) * dome + 0.1f * dome) +
                            0.04f * noise * stone);
        const float g = 0.16f + 0.16f * unit(v.cellId, 1);
        const vec3 rock = vec3(g * 1.03f, g, g * 0.94f) * (0.9f + 0.12f * noise);
        t.albedo[p.i] = glm::mix(vec3(0.11f, 0.085f, 0.06f), rock, stone);
        // Tops are worn smoother than the stone's sides; the dirt in the gaps is matte.
        t.roughness[p.i] = glm::mix(0.95f, sat(0.78f - 0.2f * dome + 0.05f * noise), stone);
        t.occlusion[p.i] = glm::mix(0.35f, 1.0f, smoothstep(0.0f, 0.3f, edge));
    });
}

void woodPlanks(TextureSet& t)
{
    t.depth = 0.008f;
    constexpr int kPlanks = 5;
    forEachTexel(t, [&](Texel p) {
        const int plank = std::min(int(p.uv.y * kPlanks), kPlanks - 1);
        const float fy = p.uv.y * kPlanks - float(plank);
        const std::uint32_t id = hash32(std::uint32_t(plank) + 41);
        const float seam = unit(id); // each board's butt joint sits at its own u
        const float fu = glm::fract(p.uv.x - seam);
        const float edge = std::min(std::min(fy, 1.0f - fy) / kPlanks, std::min(fu, 1.0f - fu));
        const float board = smoothstep(0.0008f, 0.003f, edge);
        // Grain streaks along u (a 2 x 40 lattice stretches the noise 20:1) bend the growth rings.
        const float streak = fbm(vec2(p.uv.x * 2.0f, p.uv.y * 40.0f), ivec2(2, 40), 4, 42);
        const float rings = 0.5f + 0.5f * std::sin(kTwoPi * (p.uv.y * 30.0f + 2.5f * streak + 10.0f * unit(id, 1)));
        const float late = rings * rings * rings;
        const float tint = 0.85f + 0.3f * unit(id, 2);
        t.albedo[p.i] = glm::mix(vec3(0.46f, 0.27f, 0.13f), vec3(0.24f, 0.12f, 0.05f), late) * tint * glm::mix(0.5f, 1.0f, board);
        t.roughness[p.i] = glm::mix(0.9f, sat(0.5f + 0.15f * late), board);
        t.height[p.i] = sat(board * (0.9f - 0.05f * late + 0.03f * streak));
        t.occlusion[p.i] = glm::mix(0.4f, 1.0f, board);
    });
}

void brushedMetal(TextureSet& t)
{
    t.depth = 0.0005f;
    forEachTexel(t, [&](Texel p) {
        // Streaks along u: the lattice is 64 times finer across than along.
        const float streak = 0.6f * valueNoise(vec2(p.uv.x * 4.0f, p.uv.y * 256.0f), ivec2(4, 256), 51) +
                             0.4f * valueNoise(vec2(p.uv.x * 8.0f, p.uv.y * 512.0f), ivec2(8, 512), 52);
        const float smudge = fbm(p.uv * 3.0f, ivec2(3), 3, 53);
        t.albedo[p.i] = vec3(0.913f, 0.922f, 0.924f) * (0.96f + 0.04f * streak);
        t.metallic[p.i] = 1.0f;
        t.roughness[p.i] = sat(0.3f + 0.12f * (streak - 0.5f) + 0.05f * smudge);
        t.height[p.i] = sat(0.5f + 0.5f * (streak - 0.5f));
    });
}

void gold(TextureSet& t)
{
    t.depth = 0.002f;
    forEachTexel(t, [&](Texel p) {
        const float smudge = fbm(p.uv * 4.0f, ivec2(4), 5, 61);
        const float micro = valueNoise(p.uv * 128.0f, ivec2(128), 62);
        t.albedo[p.i] = vec3(1.0f, 0.766f, 0.336f);
        t.metallic[p.i] = 1.0f;
        t.roughness[p.i] = sat(0.16f + 0.12f * std::max(smudge, 0.0f) + 0.03f * micro);
        t.height[p.i] = sat(0.5f + 0.2f * smudge + 0.05f * micro);
    });
}

void hammeredCopper(TextureSet& t)
{
    t.depth = 0.006f;
    forEachTexel(t, [&](Texel p) {
        const VoronoiSample v = voronoi(p.uv * 12.0f, ivec2(12), 31, 0.85f);
        const float dent = smoothstep(0.0f, 0.75f, v.f1); // each blow leaves a round dent
        const float tarnish = fbm(p.uv * 5.0f, ivec2(5), 4, 32);
        t.albedo[p.i] = vec3(0.955f, 0.638f, 0.538f) * (0.9f + 0.08f * tarnish);
        t.metallic[p.i] = 1.0f;
        t.roughness[p.i] = sat(0.24f + 0.1f * tarnish + 0.05f * (1.0f - dent));
        t.height[p.i] = sat(0.2f + 0.75f * dent);
    });
}

void roughPlastic(TextureSet& t)
{
    t.depth = 0.0015f;
    forEachTexel(t, [&](Texel p) {
        const float micro = fbm(p.uv * 64.0f, ivec2(64), 3, 71);
        t.albedo[p.i] = vec3(0.60f, 0.12f, 0.04f);
        t.roughness[p.i] = sat(0.55f + 0.05f * micro);
        t.height[p.i] = sat(0.5f + 0.5f * micro);
    });
}

void rubberMat(TextureSet& t)
{
    t.depth = 0.01f;
    constexpr float kDots = 16.0f;
    forEachTexel(t, [&](Texel p) {
        const vec2 f = glm::fract(p.uv * kDots) - 0.5f;
        const float r = glm::length(f);
        const float dot = 1.0f - smoothstep(0.22f, 0.3f, r); // anti-slip studs
        const float grain = valueNoise(p.uv * 256.0f, ivec2(256), 81);
        t.albedo[p.i] = vec3(0.025f, 0.025f, 0.027f) * (0.9f + 0.2f * grain);
        t.roughness[p.i] = sat(0.85f + 0.08f * grain - 0.1f * dot);
        t.height[p.i] = sat(0.3f + 0.6f * dot * std::sqrt(sat(1.0f - r * r * 4.0f)) + 0.03f * grain);
        t.occlusion[p.i] = 1.0f - 0.3f * smoothstep(0.28f, 0.34f, r) * (1.0f - smoothstep(0.34f, 0.45f, r));
    });
}

void ceramicTiles(TextureSet& t)
{
    t.depth = 0.01f;
    constexpr int kTiles = 4;
    forEachTexel(t, [&](Texel p) {
        const vec2 q = p.uv * float(kTiles);
        const vec2 f = glm::fract(q);
        const std::uint32_t id = hashCell(int(q.x), int(q.y), ivec2(kTiles), 91);
        const float edge = std::min(std::min(f.x, 1.0f - f.x), std::min(f.y, 1.0f - f.y)) / kTiles;
        const float tile = smoothstep(0.003f, 0.007f, edge);
        const float glaze = fbm(p.uv * 8.0f, ivec2(8), 4, 92);
        const vec3 tileColour = vec3(0.18f, 0.36f, 0.42f) * (0.9f + 0.2f * unit(id)) * (0.97f + 0.05f * glaze);
        t.albedo[p.i] = glm::mix(vec3(0.36f, 0.34f, 0.31f), tileColour, tile);
        t.roughness[p.i] = glm::mix(0.9f, sat(0.08f + 0.04f * glaze), tile);
        t.height[p.i] = sat(0.3f + tile * (0.65f + 0.02f * glaze));
        t.occlusion[p.i] = glm::mix(0.6f, 1.0f, smoothstep(0.0f, 0.012f, edge));
    });
}

void rustyMetal(TextureSet& t)
{
    t.depth = 0.004f;
    forEachTexel(t, [&](Texel p) {
        const float patches = fbm(p.uv * 4.0f, ivec2(4), 5, 101) + 0.25f * fbm(p.uv * 32.0f, ivec2(32), 3, 102);
        const float rust = smoothstep(-0.05f, 0.12f, patches);
        const float flakes = valueNoise(p.uv * 160.0f, ivec2(160), 103);
        const vec3 rustColour = vec3(0.28f, 0.10f, 0.04f) * (0.75f + 0.45f * flakes);
        t.albedo[p.i] = glm::mix(vec3(0.56f, 0.57f, 0.58f), rustColour, rust);
        t.metallic[p.i] = 1.0f - rust;
        t.roughness[p.i] = glm::mix(0.35f, 0.85f + 0.1f * flakes, rust);
        t.height[p.i] = sat(0.45f + rust * (0.25f + 0.2f * flakes));
        t.occlusion[p.i] = 1.0f - 0.25f * rust * (1.0f - flakes);
    });
}

const std::vector<std::pair<std::string, std::function<void(TextureSet&)>>>& generators()
{
    static const std::vector<std::pair<std::string, std::function<void(TextureSet&)>>> table = {
        {"concrete", concrete},          {"sand_dunes", sandDunes},   {"bricks", bricks},
        {"cobblestone", cobblestone},    {"wood_planks", woodPlanks}, {"brushed_metal", brushedMetal},
        {"gold", gold},                  {"hammered_copper", hammeredCopper},
        {"rough_plastic", roughPlastic}, {"rubber", rubberMat},      {"ceramic_tiles", ceramicTiles},
        {"rusty_metal", rustyMetal},
        {"varnished_wood", woodPlanks}, // the same boards under a clear coat (resources/presets)
    };
    return table;
}

} // namespace

const std::vector<std::string>& presetGeneratorNames()
{
    static const std::vector<std::string> names = [] {
        std::vector<std::string> n;
        for (const auto& g : generators())
            n.push_back(g.first);
        return n;
    }();
    return names;
}

std::optional<TextureSet> generatePresetTextures(const std::string& name, int size)
{
    for (const auto& [generatorName, generate] : generators())
        if (generatorName == name) {
            TextureSet set(size);
            generate(set);
            return set;
        }
    return std::nullopt;
}

} // namespace lookbench::procedural
