// The classic tutorial pipeline's background (see tutorial_pbr.frag.glsl): the environment cube at
// LOD 0, Reinhard and gamma 2.2, drawn after the spheres where the depth is still 1.
layout(binding = 8) uniform samplerCube uEnvironmentMap;

in vec3 vDirection;
layout(location = 0) out vec4 outColor;

void main()
{
    vec3 color = textureLod(uEnvironmentMap, vDirection, 0.0).rgb;
    color = color / (color + vec3(1.0));
    outColor = vec4(pow(color, vec3(1.0 / 2.2)), 1.0);
}
