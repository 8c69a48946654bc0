// Evaluates SH9 irradiance (already E / pi) into the irradiance cube, as sh9Evaluate() in
// renderer/math/sh9.h. Negative lobes of the order-2 approximation (opposite a strong sun) are
// clamped to 0: irradiance cannot be negative.
#include "../common/cube_map.glsl"
#include "sh9.glsl"

layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;
layout(std430, binding = 1) readonly buffer Coefficients { vec4 coefficients[9]; };
layout(rgba32f, binding = 0) uniform writeonly imageCube uIrradiance;
layout(location = 0) uniform int uSize;

void main()
{
    ivec3 id = ivec3(gl_GlobalInvocationID);
    if (id.x >= uSize || id.y >= uSize)
        return;
    vec3 n = normalize(cubeFaceDirection(id.z, (vec2(id.xy) + 0.5) / float(uSize)));
    float y[9];
    sh9Basis(n, y);
    vec3 e = vec3(0.0);
    for (int i = 0; i < 9; ++i)
        e += coefficients[i].rgb * y[i];
    imageStore(uIrradiance, id, vec4(max(e, vec3(0.0)), 1.0));
}
