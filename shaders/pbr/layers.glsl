// The layered lobes over the base (docs/lobe-clearcoat.md, docs/lobe-sheen.md), compiled only under
// MATERIAL_CLEARCOAT / MATERIAL_SHEEN. The base's light (split-sum IBL, lights, transmission) is
// summed as before; each lobe sums its own light, and composeLayers() stacks them the glTF way:
//   color = coat coatLight + (1 - coat E_coat(NcdotV)) (sheenLight + (1 - max(sheenColor) min(E, 1)) base)
// E_coat = F0 A + B at the coat's roughness (its albedo; glTF's F_coat(NcdotV) for a smooth coat),
// E = the sheen table's albedo; the sheen lobe is scaled by 1 / max(E, 1) (never reflects more than
// it receives). C++ twin of the formula: layeredBrdfCosine() in renderer/math/layered_brdf.h.
#include "common/layered_brdf.glsl"
#include "pbr/ibl.glsl"
#include "pbr/material_uniforms.glsl"

// renderer/math/layered_brdf.h kMinSheenRoughness: the sheen roughness floor, applied after its texture.
const float MIN_SHEEN_ROUGHNESS = 0.07;

// E(NdotV, sheen roughness) and where its light comes from, RG32F (renderer/ibl/sheen_lut.h)
layout(binding = 13) uniform sampler2D uSheenLut;

struct LayerInfo {
    float clearcoat;
    float clearcoatRoughness; // perceptual, clamped to the shading minimum on the CPU
    vec3 Nc;                  // the coat's normal: geometric, or its own normal map
    float NcdotV;
    vec2 coatLut;             // the BRDF LUT at (NcdotV, coat roughness)
    float coatAlbedo;         // E_coat = F0 A + B: what the coat reflects, taken from everything below
    vec3 sheenColor;
    float sheenRoughness;     // clamped to 0.07 on the CPU
    float sheenAlbedo;        // min(E(NdotV, sheen roughness), 1): the scaled lobe's albedo
    float sheenNormalisation; // 1 / max(E, 1)
    float sheenScaling;       // 1 - max(sheenColor) min(E, 1): what the sheen leaves to the base
    float sheenDirectionSine; // sheenDominantDirection's s
};

// uv: where the lobes' factor textures are read (each factor times its texture, glTF's channels).
LayerInfo layerInfo(vec3 N, vec3 Nc, vec3 V, float NdotV, vec2 uv)
{
    LayerInfo l;
    l.clearcoat = 0.0;
    l.clearcoatRoughness = 1.0;
    l.Nc = Nc;
    l.NcdotV = 1.0;
    l.coatLut = vec2(0.0);
    l.coatAlbedo = 0.0;
    l.sheenColor = vec3(0.0);
    l.sheenRoughness = 1.0;
    l.sheenAlbedo = 0.0;
    l.sheenNormalisation = 1.0;
    l.sheenScaling = 1.0;
    l.sheenDirectionSine = 0.0;
#ifdef MATERIAL_CLEARCOAT
    l.clearcoat = uClearcoat.x * texture(uClearcoatMap, slotUv(UV_CLEARCOAT, uv)).r;
    l.clearcoatRoughness = clamp(uClearcoat.y * texture(uClearcoatRoughnessMap, slotUv(UV_CLEARCOAT_ROUGHNESS, uv)).g,
                                 MIN_SHADING_ROUGHNESS, 1.0);
    l.NcdotV = clamp(dot(Nc, V), 1e-4, 1.0);
    l.coatLut = brdfLut(l.NcdotV, l.clearcoatRoughness);
    l.coatAlbedo = CLEARCOAT_F0 * l.coatLut.x + l.coatLut.y;
#endif
#ifdef MATERIAL_SHEEN
    l.sheenColor = uSheen.rgb * texture(uSheenColorMap, slotUv(UV_SHEEN_COLOR, uv)).rgb;
    l.sheenRoughness = clamp(uSheen.a * texture(uSheenRoughnessMap, slotUv(UV_SHEEN_ROUGHNESS, uv)).a,
                             MIN_SHEEN_ROUGHNESS, 1.0);
    vec2 sheenLut = texture(uSheenLut, vec2(NdotV, l.sheenRoughness)).rg;
    float E = sheenLut.r;
    l.sheenDirectionSine = sheenLut.g;
    l.sheenAlbedo = min(E, 1.0);
    l.sheenNormalisation = 1.0 / max(E, 1.0);
    l.sheenScaling = max(1.0 - max(l.sheenColor.r, max(l.sheenColor.g, l.sheenColor.b)) * l.sheenAlbedo, 0.0);
#endif
    return l;
}

#ifdef USE_IBL
// Split sum at the coat's roughness around its own dominant direction: prefiltered * (F0 A + B).
vec3 clearcoatIbl(LayerInfo l, vec3 V)
{
    vec3 R = specularDominantDirection(l.Nc, reflect(-V, l.Nc), l.NcdotV, l.clearcoatRoughness, vec3(CLEARCOAT_F0), vec3(1.0));
    return iblPrefiltered(R, l.clearcoatRoughness) * l.coatAlbedo;
}

// Where the sheen lobe's light comes from: its centroid, s the sine of its angle from N toward V (C++
// twin and the table: renderer/math/sheen_dominant_direction.h).
vec3 sheenDominantDirection(vec3 N, vec3 V, float s)
{
    vec3 t = V - dot(N, V) * N;
    float len = length(t);
    vec3 T = len > 1e-6 ? t / len : vec3(0.0);
    s *= min(len / 0.176, 1.0); // kSheenDirectionFadeSine: near N the lobe turns symmetric
    return normalize(sqrt(max(1.0 - s * s, 0.0)) * N + s * T);
}

// The sheen's environment light: its albedo times the cosine-weighted mean radiance (the irradiance
// map) around the lobe's dominant direction, as a wide lobe sees it; docs/lobe-sheen.md measures this
// against the reference.
vec3 sheenIbl(LayerInfo l, vec3 N, vec3 V)
{
    return iblIrradiance(sheenDominantDirection(N, V, l.sheenDirectionSine)) * l.sheenColor * l.sheenAlbedo;
}
#endif

// The coat and sheen lobes for one light direction, times NdotL (the coat with the direct-light k).
float clearcoatPunctual(LayerInfo l, vec3 V, vec3 L)
{
    return clearcoatBrdfCosine(l.clearcoatRoughness, smithKDirect(l.clearcoatRoughness), l.Nc, V, L);
}

vec3 sheenPunctual(LayerInfo l, vec3 N, vec3 V, vec3 L)
{
    return l.sheenColor * (sheenBrdfCosine(l.sheenRoughness, N, V, L) * l.sheenNormalisation);
}

vec3 composeLayers(LayerInfo l, vec3 base, vec3 sheenLight, vec3 coatLight)
{
    vec3 under = base * l.sheenScaling + sheenLight;
    return under * (1.0 - l.clearcoat * l.coatAlbedo) + l.clearcoat * coatLight;
}
