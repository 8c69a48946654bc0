// The resolve of a multisampled frame, with the sky composited behind it. The forward pass clears
// the samples to transparent black and does not draw the sky; opaque surfaces write alpha 1 and
// blended ones premultiplied colour over it (ONE, ONE_MINUS_SRC_ALPHA), so each sample holds its
// surfaces' colour C and coverage a, and C + (1 - a) sky is what drawing the sky first would have
// left in it. The sky of all samples is the one at the pixel centre, where a rasterised skybox
// evaluates it too, so the box filter of the samples is
//     (sum C + (N - sum a) sky) / N
// with one sky lookup per pixel instead of a sky fragment and N sample writes. Writes scene-linear
// HDR into the resolve texture, or with DIRECT_DISPLAY the displayed picture (sceneOutput()).
#include "scene/frame_uniforms.glsl"
#include "scene/sky_radiance.glsl"
#include "display/direct_display.glsl"

#ifndef RESOLVE_SAMPLES
#error "scene/sky_resolve.frag.glsl: define RESOLVE_SAMPLES, the target's sample count"
#endif

// Image loads: on llvmpipe the cheapest way to read the samples (a blit's resolve and texelFetch
// from a sampler2DMS cost more).
layout(binding = 0, rgba16f) uniform readonly image2DMS uSamples;
layout(location = 0) uniform vec2 uInverseTargetSize;
layout(location = 0) out vec4 outColor;

void main()
{
    vec4 sum = vec4(0.0);
    for (int i = 0; i < RESOLVE_SAMPLES; ++i)
        sum += imageLoad(uSamples, ivec2(gl_FragCoord.xy), i);
    // The pixel centre's ray: its point on the near plane in the sky's frame (rotation-only view,
    // eye at the origin), w > 0. The skybox interpolates the same direction across its faces.
    vec2 ndc = gl_FragCoord.xy * uInverseTargetSize * 2.0 - 1.0;
    vec3 direction = (uSkyInverseViewProjection * vec4(ndc, -1.0, 1.0)).xyz;
    float skyWeight = max(float(RESOLVE_SAMPLES) - sum.a, 0.0);
    outColor = sceneOutput((sum.rgb + skyWeight * skyRadiance(direction)) * (1.0 / float(RESOLVE_SAMPLES)));
}
