// The point light's gizmo: a small unlit sphere at the light's position.
#include "scene/frame_uniforms.glsl"

layout(location = 0) in vec3 aPosition;

void main()
{
    gl_Position = uViewProjection * (uModel * vec4(aPosition, 1.0));
}
