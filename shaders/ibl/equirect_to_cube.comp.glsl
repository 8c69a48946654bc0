// Lat-long HDRI -> environment cube mip 0. One invocation per cube texel; z = face.
// The source's mip is chosen from the footprint ratio so a large HDRI does not alias into the cube.
#include "../common/lat_long.glsl"
#include "../common/cube_map.glsl"

layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;
layout(binding = 0) uniform sampler2D u_latLong;
layout(rgba32f, binding = 0) uniform writeonly imageCube u_cube;
uniform int u_size;
uniform float u_sourceLod;

void main()
{
    ivec3 id = ivec3(gl_GlobalInvocationID);
    if (id.x >= u_size || id.y >= u_size)
        return;
    vec3 dir = normalize(cubeFaceDirection(id.z, (vec2(id.xy) + 0.5) / float(u_size)));
    vec3 radiance = textureLod(u_latLong, latLongUvFromDirection(dir), u_sourceLod).rgb;
    imageStore(u_cube, id, vec4(radiance, 1.0));
}
