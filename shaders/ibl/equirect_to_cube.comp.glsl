// Lat-long HDRI -> environment cube mip 0. One invocation per cube texel; z = face.
// The source's mip is chosen from the footprint ratio so a large HDRI does not alias into the cube.
#include "../common/lat_long.glsl"
#include "../common/cube_map.glsl"

layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;
layout(binding = 0) uniform sampler2D uLatLong;
layout(rgba32f, binding = 0) uniform writeonly imageCube uCube;
layout(location = 0) uniform int uSize;
layout(location = 1) uniform float uSourceLod;

void main()
{
    ivec3 id = ivec3(gl_GlobalInvocationID);
    if (id.x >= uSize || id.y >= uSize)
        return;
    vec3 dir = normalize(cubeFaceDirection(id.z, (vec2(id.xy) + 0.5) / float(uSize)));
    vec3 radiance = textureLod(uLatLong, latLongFromDirection(dir), uSourceLod).rgb;
    imageStore(uCube, id, vec4(radiance, 1.0));
}
