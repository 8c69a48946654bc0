#pragma once
// The shadow depth program's variant for one caster (render/shadow_pass.h, render/sun_shadow_pass.h).
// Opaque casters use variant 0, the plain depth-only program with no material, texture or UV: the
// cheapest path, as before. Masked casters test their cutoff (SHADOW_ALPHA_MASK); blended ones
// cover a fraction of texels equal to their opacity (SHADOW_ALPHA_DITHER, math/shadow_alpha.h).
// These defines belong to the depth program alone: no ShaderFeature bit, the PBR key is unchanged.

#include "gl/shader_library.h"
#include "render/shader_key.h"

#include <functional>

namespace lookbench::render {

enum ShadowDepthBit : unsigned {
    kShadowAlphaMask = 1u << 0,   // alpha mode mask: discard below the cutoff
    kShadowAlphaDither = 1u << 1, // alpha mode blend: ordered dither of the opacity
    kShadowBaseColorMap = 1u << 2, // the opacity includes the base colour map's alpha
    kShadowTextureTransforms = 1u << 3, // the map reads its own UV slot (a glTF model's per-slot UVs)
    kShadowUv1 = 1u << 4,               // ... on TEXCOORD_1
};
constexpr unsigned kShadowDepthVariantCount = 1u << 5;

// 0 for a caster whose key has neither ALPHA_MASK nor ALPHA_BLEND; otherwise its alpha test and,
// from the same key, the base colour map and UV bits the test needs.
unsigned shadowDepthVariant(const ShaderKey& casterKey);
ShaderDefines shadowDepthDefines(unsigned variant);

// The pass's depth program for a variant (its vertex stage is the pass's own).
using ShadowDepthProgramFor = std::function<GLuint(unsigned variant)>;

} // namespace lookbench::render
