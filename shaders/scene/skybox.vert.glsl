// Skybox: the cube is drawn around the eye with the view's rotation only and z = w, so it lands on
// the far plane (depth 1) whatever the near and far planes are.
#include "scene/frame_uniforms.glsl"

layout(location = 0) in vec3 aPosition;
out vec3 vDirection; // in the environment's frame (scene/sky_radiance.glsl)

void main()
{
    vDirection = environmentDirection(aPosition);
    vec4 clip = uSkyViewProjection * vec4(aPosition, 1.0);
    gl_Position = clip.xyww;
}
