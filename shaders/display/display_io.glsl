// What both display fragment shaders (built-in tonemappers, OCIO) share: inputs, uniforms, output.
#include "display/tonemap.glsl"
#include "display/encoding.glsl"

layout(binding = 0) uniform sampler2D u_hdr;
layout(location = 0) uniform vec2 u_targetSize;
layout(location = 1) uniform float u_exposureScale; // 2^EV; 1 with OCIO, whose own exposure is dynamic
layout(location = 2) uniform float u_whitePoint;
layout(location = 3) uniform int u_encoding;
layout(location = 4) uniform float u_gamma;
layout(location = 5) uniform int u_view;
layout(location = 6) uniform bool u_encode; // false: write the tonemapped linear value

layout(location = 0) out vec4 o_colour;

vec3 exposedTexel()
{
    return texture(u_hdr, gl_FragCoord.xy / u_targetSize).rgb * u_exposureScale;
}

// `mapped`: the tonemapped linear value; `display`: its display encoding.
void writeResult(vec3 mapped, vec3 display)
{
    vec3 result = u_encode ? display : mapped;
    if (u_view == VIEW_CLIPPING)
        result = clippingIndicator(display, result);
    o_colour = vec4(result, 1.0);
}
