// The difference view: the relative luminance error of the real-time frame against the reference
// mean as a signed heat map (heatmap.glsl), full colour at +-range; sky pixels (no object coverage)
// are a flat dark grey so the objects stand out. Drawn with display/fullscreen.vert.glsl.
#include "reference/heatmap.glsl"

layout(binding = 0) uniform sampler2D uRealtime;
layout(binding = 1) uniform sampler2D uMean;
layout(location = 0) uniform vec4 uView; // x: range (relative error at full colour), yz: target size

layout(location = 0) out vec4 outColor;

void main()
{
    ivec2 size = textureSize(uMean, 0);
    ivec2 p = clamp(ivec2(gl_FragCoord.xy * vec2(size) / uView.yz), ivec2(0), size - 1);
    vec4 mean = texelFetch(uMean, p, 0);
    vec3 rt = texelFetch(uRealtime, p, 0).rgb;
    float coverage = clamp(mean.a - 1.0, 0.0, 1.0);
    vec3 heat = differenceHeatColour(relativeLuminanceError(rt, mean.rgb) / max(uView.x, 1e-6));
    outColor = vec4(mix(vec3(0.12), heat, coverage), 1.0);
}
