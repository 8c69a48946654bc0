// The background drawn as geometry at infinity (1-sample frames and the reference mode; multisampled
// frames composite it in scene/sky_resolve.frag.glsl instead).
#include "scene/frame_uniforms.glsl"
#ifdef SKY_FACES
// The same unit as the environment cube (sky_radiance.glsl), which this program does not declare.
layout(binding = 8) uniform sampler2DArray uSkyFaces; // scene/sky_faces.comp.glsl
in vec2 vFaceCoord;
flat in float vLayer;
flat in float vScale;
#else
// Included here only: includes are once per program, and frame_uniforms.glsl came first above.
#include "scene/sky_radiance.glsl"
in vec3 vDirection; // environment frame, not normalised: a cube lookup divides by the major axis itself
#endif
#include "display/direct_display.glsl"
layout(location = 0) out vec4 outColor;

void main()
{
    // uSky carries the display exposure in a direct-display frame (and 1 otherwise).
#ifdef SKY_FACES
    outColor = exposedSceneOutput(textureLod(uSkyFaces, vec3(vFaceCoord, vLayer), 0.0).rgb * vScale);
#else
    outColor = exposedSceneOutput(skyRadiance(vDirection, uSky.x, uSky.y));
#endif
}
