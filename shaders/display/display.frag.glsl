// The display pass: scene-linear HDR texel -> exposure -> tonemapper -> display encoding
// (CONVENTIONS.md, "Display"). display_ocio.frag.glsl is the same with an OCIO display/view.
#include "display/display_io.glsl"

void main()
{
    vec3 exposed = exposedTexel();
    if (u_view == VIEW_FALSE_COLOUR) {
        o_colour = vec4(falseColour(guardInput(exposed)), 1.0);
        return;
    }
    vec3 mapped = tonemap(guardInput(exposed), u_whitePoint);
    writeResult(mapped, encodeDisplay(mapped, u_encoding, u_gamma));
}
