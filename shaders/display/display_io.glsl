// What both display fragment shaders (built-in tonemappers, OCIO) share: inputs, uniforms, output.
#include "display/tonemap.glsl"
#include "display/encoding.glsl"

layout(binding = 0) uniform sampler2D uHdr;
layout(location = 0) uniform vec2 uTargetSize;
layout(location = 1) uniform float uExposureScale; // 2^EV; 1 with OCIO, whose own exposure is dynamic
layout(location = 2) uniform float uWhitePoint;
layout(location = 3) uniform int uEncoding;
layout(location = 4) uniform float uGamma;
layout(location = 5) uniform int uDisplayView;
layout(location = 6) uniform bool uEncode; // false: write the tonemapped linear value

layout(location = 0) out vec4 o_colour;

vec3 exposedTexel()
{
    return texture(uHdr, gl_FragCoord.xy / uTargetSize).rgb * uExposureScale;
}

// `mapped`: the tonemapped linear value; `display`: its display encoding.
void writeResult(vec3 mapped, vec3 display)
{
    vec3 result = uEncode ? display : mapped;
    if (uDisplayView == VIEW_CLIPPING)
        result = clippingIndicator(display, result);
    o_colour = vec4(result, 1.0);
}
