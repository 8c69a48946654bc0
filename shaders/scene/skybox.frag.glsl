// The background drawn as geometry at infinity (1-sample frames and the reference mode; multisampled
// frames composite it in scene/sky_resolve.frag.glsl instead).
#include "scene/sky_radiance.glsl"
#include "display/direct_display.glsl"

in vec3 vDirection; // environment frame, not normalised: a cube lookup divides by the major axis itself
layout(location = 0) out vec4 outColor;

void main()
{
    // uSky carries the display exposure in a direct-display frame (and 1 otherwise).
    outColor = exposedSceneOutput(skyRadiance(vDirection, uSky.x, uSky.y));
}
