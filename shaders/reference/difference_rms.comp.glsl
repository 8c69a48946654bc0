// Per-workgroup sums for the RMS difference between the real-time frame and the reference mean over
// object pixels, weighted by coverage (reference alpha - 1, see pbr.frag.glsl). The host adds the
// groups' partial sums in double precision.
#include "reference/heatmap.glsl"

layout(local_size_x = 16, local_size_y = 16) in;

layout(binding = 0) uniform sampler2D uRealtime;
layout(binding = 1) uniform sampler2D uMean;
layout(std430, binding = 0) writeonly buffer PartialSums {
    vec4 uPartial[]; // x: sum cov * mean over rgb of diff^2, y: sum cov * relative error^2, z: sum cov
};

shared vec3 sSums[256];

void main()
{
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    ivec2 size = textureSize(uMean, 0);
    vec3 s = vec3(0.0);
    if (all(lessThan(p, size))) {
        vec4 mean = texelFetch(uMean, p, 0);
        vec3 rt = texelFetch(uRealtime, p, 0).rgb;
        float coverage = clamp(mean.a - 1.0, 0.0, 1.0);
        vec3 d = rt - mean.rgb;
        float rel = relativeLuminanceError(rt, mean.rgb);
        s = coverage * vec3(dot(d, d) / 3.0, rel * rel, 1.0);
    }
    uint i = gl_LocalInvocationIndex;
    sSums[i] = s;
    barrier();
    for (uint stride = 128u; stride > 0u; stride >>= 1u) {
        if (i < stride)
            sSums[i] += sSums[i + stride];
        barrier();
    }
    if (i == 0u)
        uPartial[gl_WorkGroupID.y * gl_NumWorkGroups.x + gl_WorkGroupID.x] = vec4(sSums[0], 0.0);
}
