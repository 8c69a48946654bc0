#pragma once
// Which shadow-map texels an alpha-tested caster covers (docs/opacity.md). Mask: where its opacity
// reaches the cutoff, as its own pixels are kept. Blend: a fraction of texels equal to its opacity,
// picked by a 4 x 4 ordered (Bayer) dither of the map's texel, so the same texels every frame for a
// still light and caster (nothing flickers) and every 4 x 4 block holds round(16 opacity) of them;
// the shadow's PCF then averages the pattern into a shadow of density ~ opacity. GLSL twins of the
// same names: shaders/scene/shadow_depth.frag.glsl.

#include <algorithm>
#include <cstdint>

namespace lookbench::shadow {

// The dither threshold at shadow-map texel (x, y): (Bayer rank + 0.5) / 16, in (0, 1), so opacity 0
// covers no texel and opacity 1 every texel.
inline float shadowDitherThreshold(std::uint32_t x, std::uint32_t y)
{
    static constexpr int kBayer[16] = {0, 8, 2, 10, 12, 4, 14, 6, 3, 11, 1, 9, 15, 7, 13, 5};
    return (float(kBayer[(y & 3u) * 4u + (x & 3u)]) + 0.5f) / 16.0f;
}

// A blended caster writes depth at (x, y) when its opacity there is above the texel's threshold.
inline bool shadowDitherCovers(float opacity, std::uint32_t x, std::uint32_t y)
{
    return opacity > shadowDitherThreshold(x, y);
}

// A masked caster writes depth where the PBR program keeps its pixel (opacity >= cutoff).
inline bool shadowMaskCovers(float opacity, float cutoff)
{
    return !(opacity < cutoff);
}

// The fraction of texels a uniform opacity covers over one 4 x 4 block: round(16 opacity) / 16.
inline float shadowDitherCoverage(float opacity)
{
    int covered = 0;
    for (std::uint32_t y = 0; y < 4; ++y)
        for (std::uint32_t x = 0; x < 4; ++x)
            covered += shadowDitherCovers(opacity, x, y) ? 1 : 0;
    return float(covered) / 16.0f;
}

} // namespace lookbench::shadow
