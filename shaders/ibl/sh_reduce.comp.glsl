// Adds the SH9 partial sums and applies the cosine-lobe factors A_l / pi (1, 2/3, 1/4), so the result
// evaluates to E(n) / pi directly (the factors of sh9RadianceToIrradianceOverPi() in renderer/math/sh9.h).
// One work group of 64 invocations.
layout(local_size_x = 64) in;
layout(std430, binding = 0) readonly buffer Partials { vec4 partials[]; };
layout(std430, binding = 1) writeonly buffer Coefficients { vec4 coefficients[9]; };
layout(location = 0) uniform int uGroups;

shared vec3 s_sum[64][9];

void main()
{
    uint local = gl_LocalInvocationIndex;
    vec3 sum[9];
    for (int i = 0; i < 9; ++i)
        sum[i] = vec3(0.0);
    for (int g = int(local); g < uGroups; g += 64)
        for (int i = 0; i < 9; ++i)
            sum[i] += partials[g * 9 + i].rgb;
    for (int i = 0; i < 9; ++i)
        s_sum[local][i] = sum[i];
    barrier();
    for (uint stride = 32u; stride > 0u; stride >>= 1u) {
        if (local < stride)
            for (int i = 0; i < 9; ++i)
                s_sum[local][i] += s_sum[local + stride][i];
        barrier();
    }
    if (local == 0u) {
        const float band[9] = float[9](1.0, 2.0 / 3.0, 2.0 / 3.0, 2.0 / 3.0, 0.25, 0.25, 0.25, 0.25, 0.25);
        for (int i = 0; i < 9; ++i)
            coefficients[i] = vec4(s_sum[0][i] * band[i], 0.0);
    }
}
