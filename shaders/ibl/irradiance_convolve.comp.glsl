// Direct cosine convolution: E(n) / pi = (1 / pi) sum over every texel of an environment mip of
// L max(0, n.w) dw. Exact up to the source mip's resolution; cost = output texels x source texels.
#include "../common/constants.glsl"
#include "../common/cube_map.glsl"

layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;
layout(rgba32f, binding = 0) uniform writeonly imageCube u_irradiance;
layout(rgba32f, binding = 1) uniform readonly imageCube u_source;
uniform int u_size;
uniform int u_sourceSize;

void main()
{
    ivec3 id = ivec3(gl_GlobalInvocationID);
    if (id.x >= u_size || id.y >= u_size)
        return;
    vec3 n = normalize(cubeFaceDirection(id.z, (vec2(id.xy) + 0.5) / float(u_size)));
    vec3 sum = vec3(0.0);
    for (int face = 0; face < 6; ++face)
        for (int y = 0; y < u_sourceSize; ++y)
            for (int x = 0; x < u_sourceSize; ++x) {
                vec3 w = normalize(cubeFaceDirection(face, (vec2(x, y) + 0.5) / float(u_sourceSize)));
                float c = dot(n, w);
                if (c > 0.0)
                    sum += imageLoad(u_source, ivec3(x, y, face)).rgb * (c * cubeTexelSolidAngle(ivec2(x, y), u_sourceSize));
            }
    imageStore(u_irradiance, id, vec4(sum * INV_PI, 1.0));
}
