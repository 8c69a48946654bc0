// Direct cosine convolution: E(n) / pi = (1 / pi) sum over every texel of an environment mip of
// L max(0, n.w) dw. Exact up to the source mip's resolution; cost = output texels x source texels.
#include "../common/constants.glsl"
#include "../common/cube_map.glsl"

layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;
layout(rgba32f, binding = 0) uniform writeonly imageCube uIrradiance;
layout(rgba32f, binding = 1) uniform readonly imageCube uSource;
layout(location = 0) uniform int uSize;
layout(location = 1) uniform int uSourceSize;

void main()
{
    ivec3 id = ivec3(gl_GlobalInvocationID);
    if (id.x >= uSize || id.y >= uSize)
        return;
    vec3 n = normalize(cubeFaceDirection(id.z, (vec2(id.xy) + 0.5) / float(uSize)));
    vec3 sum = vec3(0.0);
    for (int face = 0; face < 6; ++face)
        for (int y = 0; y < uSourceSize; ++y)
            for (int x = 0; x < uSourceSize; ++x) {
                vec3 w = normalize(cubeFaceDirection(face, (vec2(x, y) + 0.5) / float(uSourceSize)));
                float c = dot(n, w);
                if (c > 0.0)
                    sum += imageLoad(uSource, ivec3(x, y, face)).rgb * (c * cubeTexelSolidAngle(ivec2(x, y), uSourceSize));
            }
    imageStore(uIrradiance, id, vec4(sum * INV_PI, 1.0));
}
