// Depth of the shadow casters from the point light (render/shadow_pass.h).
#include "scene/frame_uniforms.glsl"
#include "pbr/shadow_uniforms.glsl"
#include "scene/shadow_caster_uv.glsl"

layout(location = 0) in vec3 aPosition;

void main()
{
    passCasterUvs(); // alpha-tested casters only (nothing for opaque ones)
    gl_Position = uShadowViewProjection * (uModel * vec4(aPosition, 1.0));
}
