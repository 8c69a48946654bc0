#include "scene/frame_uniforms.glsl"
#include "display/direct_display.glsl"

layout(location = 0) out vec4 outColor;

void main()
{
    outColor = sceneOutput(uObjectColor.rgb);
}
