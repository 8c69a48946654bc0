// The resolve of a multisampled frame, with the sky composited behind it. The forward pass clears
// the samples to transparent black and does not draw the sky; opaque surfaces write alpha 1 and
// blended ones premultiplied colour over it (ONE, ONE_MINUS_SRC_ALPHA), so each sample holds its
// surfaces' colour C and coverage a, and C + (1 - a) sky is what drawing the sky first would have
// left in it. The sky of all samples is the one at the pixel centre, where a rasterised skybox
// evaluates it too, so the box filter of the samples is
//     (sum C + (N - sum a) sky) / N
// with one sky lookup per pixel instead of a sky fragment and N sample writes. Writes scene-linear
// HDR into the resolve texture, or with DIRECT_DISPLAY the displayed picture (sceneOutput()).
// RESOLVE_SAMPLES 0 is the sky alone, for the pixels outside the frame's coverage rectangle
// (renderer/scene/screen_bounds.h), where no surface drew and the samples were not even cleared:
// the full resolve's value there, (0 + N sky) / N = sky, without loading them.
#include "scene/frame_uniforms.glsl"
#include "scene/sky_radiance.glsl"
#include "display/direct_display.glsl"

#ifndef RESOLVE_SAMPLES
#error "scene/sky_resolve.frag.glsl: define RESOLVE_SAMPLES, the target's sample count (0: sky only)"
#endif

#if RESOLVE_SAMPLES > 0
// Image loads: on llvmpipe the cheapest way to read the samples (a blit's resolve and texelFetch
// from a sampler2DMS cost more).
layout(binding = 0, rgba16f) uniform readonly image2DMS uSamples;
#endif
noperspective in vec3 vSkyDirection; // scene/sky_resolve.vert.glsl: the pixel centre's ray, environment frame
layout(location = 0) out vec4 outColor;

void main()
{
    vec3 sky = skyRadiance(vSkyDirection, uEnvironment.x, 1.0);
#if RESOLVE_SAMPLES > 0
    vec4 sum = vec4(0.0);
    for (int i = 0; i < RESOLVE_SAMPLES; ++i)
        sum += imageLoad(uSamples, ivec2(gl_FragCoord.xy), i);
    float skyWeight = max(float(RESOLVE_SAMPLES) - sum.a, 0.0);
    outColor = sceneOutput((sum.rgb + skyWeight * sky) * (1.0 / float(RESOLVE_SAMPLES)));
#else
    outColor = sceneOutput(sky);
#endif
}
