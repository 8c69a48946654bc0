// The display pass: scene-linear HDR texel -> exposure -> tonemapper -> display encoding
// (CONVENTIONS.md, "Display"). display_ocio.frag.glsl is the same with an OCIO display/view.
#include "display/display_io.glsl"

#ifdef DISPLAY_RESOLVE_SAMPLES
// The forward pass's multisampled target itself: the pass box-filters the samples as it reads
// them, instead of a resolve blit into a texture it would then fetch again (on llvmpipe the blit
// and the second read cost more than the tonemapper; image loads are its cheapest reads).
layout(binding = 0, rgba16f) uniform readonly image2DMS u_hdrSamples;
#endif

void main()
{
#ifdef DISPLAY_FAST_PATH
    // The everyday case (image view, sRGB encoding, target the texture's size) with no run-time
    // choices: llvmpipe runs both sides of every branch, so the general path below pays for the
    // false-colour, clipping and gamma code on every pixel even when no pixel takes it.
#ifdef DISPLAY_RESOLVE_SAMPLES
    vec3 sum = vec3(0.0);
    for (int i = 0; i < DISPLAY_RESOLVE_SAMPLES; ++i)
        sum += imageLoad(u_hdrSamples, ivec2(gl_FragCoord.xy), i).rgb;
    vec3 hdr = sum * (u_exposureScale / float(DISPLAY_RESOLVE_SAMPLES));
#else
    vec3 hdr = texelFetch(u_hdr, ivec2(gl_FragCoord.xy), 0).rgb * u_exposureScale;
#endif
    o_colour = vec4(encodeSrgb(tonemap(guardInput(hdr), u_whitePoint)), 1.0);
    return;
#elif defined(DISPLAY_RESOLVE_SAMPLES)
#error "display.frag.glsl: DISPLAY_RESOLVE_SAMPLES is a variant of DISPLAY_FAST_PATH only"
#endif
    vec3 exposed = exposedTexel();
    if (u_view == VIEW_FALSE_COLOUR) {
        o_colour = vec4(falseColour(guardInput(exposed)), 1.0);
        return;
    }
    vec3 mapped = tonemap(guardInput(exposed), u_whitePoint);
    writeResult(mapped, encodeDisplay(mapped, u_encoding, u_gamma));
}
