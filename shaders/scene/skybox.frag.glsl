// Background modes: 0 environment cube (mip 0), 1 blurred (a prefilter mip), 2 solid colour. The
// environment modes get the same rotation and 2^EV * intensity as diffuse and specular lighting.
#include "scene/frame_uniforms.glsl"

layout(binding = 6) uniform samplerCube uPrefilteredMap;
layout(binding = 8) uniform samplerCube uEnvironmentMap;

in vec3 vDirection;
layout(location = 0) out vec4 outColor;

void main()
{
    int mode = int(uEnvironment.w + 0.5);
    vec3 color = uBackgroundColor.rgb;
#ifdef USE_IBL
    vec3 dir = environmentDirection(normalize(vDirection));
    if (mode == 0)
        color = textureLod(uEnvironmentMap, dir, 0.0).rgb * uEnvironment.x;
    else if (mode == 1)
        color = textureLod(uPrefilteredMap, dir, uEnvironment.z).rgb * uEnvironment.x;
#else
    // No environment: the environment modes show black, as the lighting does.
    if (mode != 2)
        color = vec3(0.0);
#endif
    outColor = vec4(color, 1.0);
}
