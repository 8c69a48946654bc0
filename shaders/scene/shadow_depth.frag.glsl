// Depth only: the shadow map has no colour attachment. Alpha-tested casters (render/shadow_depth_variant.h)
// leave out the texels they do not cover (C++ twins: renderer/math/shadow_alpha.h): SHADOW_ALPHA_MASK
// where the opacity is below the cutoff, SHADOW_ALPHA_DITHER (blend) where it is not above the
// texel's ordered-dither threshold. The opacity is the PBR program's: base colour factor alpha times
// the base colour map's alpha at its UV slot.
#if defined(SHADOW_ALPHA_MASK) || defined(SHADOW_ALPHA_DITHER)
#include "pbr/material_uniforms.glsl"
#include "pbr/material_info.glsl"

in vec2 vUv;

float casterOpacity()
{
    float opacity = uBaseColorFactor.a;
#ifdef HAS_BASE_COLOR_MAP
    opacity *= texture(uBaseColorMap, slotUv(UV_BASE_COLOR, vUv)).a;
#endif
    return opacity;
}

float shadowDitherThreshold(ivec2 texel)
{
    const float bayer[16] = float[16](0.0, 8.0, 2.0, 10.0, 12.0, 4.0, 14.0, 6.0, 3.0, 11.0, 1.0, 9.0, 15.0, 7.0,
                                      13.0, 5.0);
    return (bayer[(texel.y & 3) * 4 + (texel.x & 3)] + 0.5) / 16.0;
}
#endif

void main()
{
#ifdef SHADOW_ALPHA_MASK
    if (casterOpacity() < uEmissive.w)
        discard;
#elif defined(SHADOW_ALPHA_DITHER)
    if (!(casterOpacity() > shadowDitherThreshold(ivec2(gl_FragCoord.xy))))
        discard;
#endif
}
