// The display pass: scene-linear HDR texel -> exposure -> tonemapper -> display encoding
// (CONVENTIONS.md, "Display"). display_ocio.frag.glsl is the same with an OCIO display/view.
#include "display/display_io.glsl"

void main()
{
#ifdef DISPLAY_FAST_PATH
    // The everyday case (image view, sRGB encoding, target the texture's size) with no run-time
    // choices: llvmpipe runs both sides of every branch, so the general path below pays for the
    // false-colour, clipping and gamma code on every pixel even when no pixel takes it.
    vec3 hdr = texelFetch(uHdr, ivec2(gl_FragCoord.xy), 0).rgb * uExposureScale;
    o_colour = vec4(encodeSrgb(tonemap(guardInput(hdr), uWhitePoint)), 1.0);
    return;
#endif
    vec3 exposed = exposedTexel();
    if (uDisplayView == VIEW_FALSE_COLOUR) {
        o_colour = vec4(falseColour(guardInput(exposed)), 1.0);
        return;
    }
    vec3 mapped = tonemap(guardInput(exposed), uWhitePoint);
    writeResult(mapped, encodeDisplay(mapped, uEncoding, uGamma));
}
