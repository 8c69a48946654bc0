// The display pass with an OpenColorIO display/view in place of tonemapper and encoding. OCIO applies
// the exposure itself (a dynamic property), so uExposureScale is 1 here.
#include "display/display_io.glsl"
// Generated per OCIO processor (served by DisplayPass): its uniforms, LUT samplers and
// vec4 OCIODisplay(vec4).
#include "display/ocio_generated.glsl"

void main()
{
    vec3 exposed = exposedTexel();
    if (uDisplayView == VIEW_FALSE_COLOUR) {
        o_colour = vec4(falseColour(guardInput(exposed)), 1.0);
        return;
    }
    // Finite in, so OCIO's LUT lookups see no NaN; negatives pass (wide-gamut scene values are legal).
    vec3 finite = clamp(mix(exposed, vec3(0.0), isnan(exposed)), vec3(-MAX_TONEMAP_INPUT), vec3(MAX_TONEMAP_INPUT));
    vec3 display = OCIODisplay(vec4(finite, 1.0)).rgb;
    display = clamp(mix(display, vec3(0.0), isnan(display)), 0.0, 1.0);
    // A view's output is display-referred already: it is both the "mapped" and the encoded value.
    writeResult(display, display);
}
