// Split-sum BRDF LUT with visible-normal sampling (Heitz 2018); renderer/math/brdf_lut_reference.cpp
// is the CPU twin (same Hammersley points, same weights). Texel (x, y): NdotV = (x + .5) / size,
// roughness = (y + .5) / size. R = A (scale), G = B (bias).
#include "../common/brdf.glsl"
#include "../common/sampling.glsl"

layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;
layout(rg32f, binding = 0) uniform writeonly image2D uLut;
layout(location = 0) uniform int uSize;
layout(location = 1) uniform uint uSampleCount;

void main()
{
    ivec2 id = ivec2(gl_GlobalInvocationID.xy);
    if (id.x >= uSize || id.y >= uSize)
        return;
    float NdotV = max((float(id.x) + 0.5) / float(uSize), 1e-4);
    float roughness = (float(id.y) + 0.5) / float(uSize);
    float alpha = roughness * roughness;
    float k = smithKIbl(roughness);
    vec3 V = vec3(sqrt(1.0 - NdotV * NdotV), 0.0, NdotV);
    float a2 = alpha * alpha;
    float g1v = 2.0 * NdotV / (NdotV + sqrt(a2 + (1.0 - a2) * NdotV * NdotV));
    float A = 0.0, B = 0.0;
    for (uint i = 0u; i < uSampleCount; ++i) {
        vec3 H = sampleGgxVisibleNormal(V, alpha, hammersley(i, uSampleCount));
        float VdotH = dot(V, H);
        vec3 L = 2.0 * VdotH * H - V;
        if (L.z <= 0.0 || VdotH <= 0.0 || H.z <= 0.0)
            continue;
        float weight = geometrySmith(NdotV, L.z, k) / g1v;
        float Fc = pow(1.0 - VdotH, 5.0);
        A += (1.0 - Fc) * weight;
        B += Fc * weight;
    }
    imageStore(uLut, id, vec4(A / float(uSampleCount), B / float(uSampleCount), 0.0, 0.0));
}
