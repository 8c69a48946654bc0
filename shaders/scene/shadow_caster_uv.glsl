// The UVs an alpha-tested shadow caster's fragment stage reads its opacity at (SHADOW_ALPHA_MASK,
// SHADOW_ALPHA_DITHER: render/shadow_depth_variant.h), passed as the PBR vertex stage passes them:
// tiled and offset by the material, or raw when each slot has its own transform. Opaque casters
// declare nothing here and pass nothing: the plain depth-only program.
#if defined(SHADOW_ALPHA_MASK) || defined(SHADOW_ALPHA_DITHER)
#include "pbr/material_uniforms.glsl"

layout(location = 3) in vec2 aUv0;
out vec2 vUv;
#ifdef HAS_UV1
layout(location = 4) in vec2 aUv1;
out vec2 vUv1;
#endif

void passCasterUvs()
{
#ifdef HAS_TEXTURE_TRANSFORMS
    vUv = aUv0;
#else
    vUv = aUv0 * uUvTransform.xy + uUvTransform.zw;
#endif
#ifdef HAS_UV1
    vUv1 = aUv1;
#endif
}
#else
void passCasterUvs()
{
}
#endif
