// SH9 projection of one environment cube mip: each 8x8 work group sums its texels' radiance times
// basis times solid angle and writes one partial sum; sh_reduce.comp.glsl adds the partials.
#include "../common/cube_map.glsl"
#include "sh9.glsl"

layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;
layout(rgba32f, binding = 0) uniform readonly imageCube uCube;
layout(std430, binding = 0) writeonly buffer Partials { vec4 partials[]; }; // 9 per work group
layout(location = 0) uniform int uSize;

shared vec3 s_sum[64][9];

void main()
{
    ivec3 id = ivec3(gl_GlobalInvocationID);
    uint local = gl_LocalInvocationIndex;
    float y[9];
    vec3 radiance = vec3(0.0);
    float weight = 0.0;
    vec3 dir = vec3(0.0, 0.0, 1.0);
    if (id.x < uSize && id.y < uSize) {
        dir = normalize(cubeFaceDirection(id.z, (vec2(id.xy) + 0.5) / float(uSize)));
        radiance = imageLoad(uCube, id).rgb;
        weight = cubeTexelSolidAngle(id.xy, uSize);
    }
    sh9Basis(dir, y);
    for (int i = 0; i < 9; ++i)
        s_sum[local][i] = radiance * (y[i] * weight);
    barrier();
    for (uint stride = 32u; stride > 0u; stride >>= 1u) {
        if (local < stride)
            for (int i = 0; i < 9; ++i)
                s_sum[local][i] += s_sum[local + stride][i];
        barrier();
    }
    if (local == 0u) {
        uint group = gl_WorkGroupID.x + gl_NumWorkGroups.x * (gl_WorkGroupID.y + gl_NumWorkGroups.y * gl_WorkGroupID.z);
        for (int i = 0; i < 9; ++i)
            partials[group * 9u + uint(i)] = vec4(s_sum[0][i], 0.0);
    }
}
