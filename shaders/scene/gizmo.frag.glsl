#include "scene/frame_uniforms.glsl"

layout(location = 0) out vec4 outColor;

void main()
{
    outColor = vec4(uObjectColor.rgb, 1.0);
}
