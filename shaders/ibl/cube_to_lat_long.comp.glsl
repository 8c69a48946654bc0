// Resamples one mip of a cube map into a lat-long image (for the EXR files of `lookbench bake`).
#include "../common/lat_long.glsl"

layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;
layout(binding = 0) uniform samplerCube u_cube;
layout(rgba32f, binding = 0) uniform writeonly image2D u_target;
uniform ivec2 u_targetSize;
uniform float u_lod;

void main()
{
    ivec2 id = ivec2(gl_GlobalInvocationID.xy);
    if (id.x >= u_targetSize.x || id.y >= u_targetSize.y)
        return;
    vec3 dir = directionFromLatLongUv((vec2(id) + 0.5) / vec2(u_targetSize));
    imageStore(u_target, id, vec4(textureLod(u_cube, dir, u_lod).rgb, 1.0));
}
