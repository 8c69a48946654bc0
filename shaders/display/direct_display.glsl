// What a forward-pass fragment writes. Normally its scene-linear radiance, for the HDR target the
// display pass reads. With DIRECT_DISPLAY the display pass's everyday program is folded in instead:
// exposure, the tonemapper (one TONEMAP_* define) and the sRGB encoding, exactly as
// display.frag.glsl's DISPLAY_FAST_PATH computes them: the 1-sample forward pass into an 8-bit
// target, or the MSAA resolve (scene/sky_resolve.frag.glsl) into the caller's; no display pass
// follows. SceneRenderer chooses it only where the two give the same picture (see its header).
// Include it after every other file: includes are once per program, and the two below are inside
// a block that is off in the HDR programs.
#include "scene/frame_uniforms.glsl"
#ifdef DIRECT_DISPLAY
#include "display/tonemap.glsl"
#include "display/encoding.glsl"
#endif

// `exposed` is radiance already times the display exposure where DIRECT_DISPLAY is on (the
// skybox's scales carry it, uSky); without it the exposure is 1 and the value is written as it is.
vec4 exposedSceneOutput(vec3 exposed)
{
#ifdef DIRECT_DISPLAY
    return vec4(encodeSrgb(tonemap(guardInput(exposed), uDisplay.y)), 1.0);
#else
    return vec4(exposed, 1.0);
#endif
}

vec4 sceneOutput(vec3 radiance)
{
#ifdef DIRECT_DISPLAY
    radiance *= uDisplay.x;
#endif
    return exposedSceneOutput(radiance);
}
