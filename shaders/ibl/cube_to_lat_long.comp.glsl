// Resamples one mip of a cube map into a lat-long image (for the EXR files of `lookbench bake`).
#include "../common/lat_long.glsl"

layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;
layout(binding = 0) uniform samplerCube uCube;
layout(rgba32f, binding = 0) uniform writeonly image2D uTarget;
layout(location = 0) uniform ivec2 uTargetSize;
layout(location = 1) uniform float uLod;

void main()
{
    ivec2 id = ivec2(gl_GlobalInvocationID.xy);
    if (id.x >= uTargetSize.x || id.y >= uTargetSize.y)
        return;
    vec3 dir = directionFromLatLong((vec2(id) + 0.5) / vec2(uTargetSize));
    imageStore(uTarget, id, vec4(textureLod(uCube, dir, uLod).rgb, 1.0));
}
