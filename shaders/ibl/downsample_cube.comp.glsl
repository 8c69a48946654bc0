// One cube mip from the one above: each texel is the solid-angle-weighted mean of its 2x2 parents,
// so the integral over the sphere is kept (GL's box mipmaps weight corner texels too much).
// A compute pass because llvmpipe's glGenerateMipmap for float cubes runs on the CPU (measured:
// docs/performance.md).
#include "../common/cube_map.glsl"

layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;
layout(rgba32f, binding = 0) uniform readonly imageCube uSource;
layout(rgba32f, binding = 1) uniform writeonly imageCube uTarget;
layout(location = 0) uniform int uTargetSize;

void main()
{
    ivec3 id = ivec3(gl_GlobalInvocationID);
    if (id.x >= uTargetSize || id.y >= uTargetSize)
        return;
    int sourceSize = 2 * uTargetSize;
    vec3 sum = vec3(0.0);
    float weight = 0.0;
    for (int dy = 0; dy < 2; ++dy)
        for (int dx = 0; dx < 2; ++dx) {
            ivec2 p = 2 * id.xy + ivec2(dx, dy);
            float w = cubeTexelSolidAngle(p, sourceSize);
            sum += imageLoad(uSource, ivec3(p, id.z)).rgb * w;
            weight += w;
        }
    imageStore(uTarget, id, vec4(sum / weight, 1.0));
}
