// One cube mip from the one above: each texel is the solid-angle-weighted mean of its 2x2 parents,
// so the integral over the sphere is kept (GL's box mipmaps weight corner texels too much).
// A compute pass because llvmpipe's glGenerateMipmap for float cubes runs on the CPU (measured:
// docs/performance.md).
#include "../common/cube_map.glsl"

layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;
layout(rgba32f, binding = 0) uniform readonly imageCube u_source;
layout(rgba32f, binding = 1) uniform writeonly imageCube u_target;
uniform int u_targetSize;

void main()
{
    ivec3 id = ivec3(gl_GlobalInvocationID);
    if (id.x >= u_targetSize || id.y >= u_targetSize)
        return;
    int sourceSize = 2 * u_targetSize;
    vec3 sum = vec3(0.0);
    float weight = 0.0;
    for (int dy = 0; dy < 2; ++dy)
        for (int dx = 0; dx < 2; ++dx) {
            ivec2 p = 2 * id.xy + ivec2(dx, dy);
            float w = cubeTexelSolidAngle(p, sourceSize);
            sum += imageLoad(u_source, ivec3(p, id.z)).rgb * w;
            weight += w;
        }
    imageStore(u_target, id, vec4(sum / weight, 1.0));
}
