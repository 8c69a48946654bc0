// GGX prefiltered specular for one mip (Karis 2013, N = V = R) with filtered importance sampling
// (Colbert & Krivanek 2007): each sample reads the environment mip whose texel solid angle matches
// the sample's share of the lobe, so a tiny bright sun is spread over the lobe instead of firing
// single samples. The sample set is the same for every texel (only the frame rotates), so the CPU
// precomputes it (math/prefilter_samples.h): L in the tangent frame, the source LOD and its weight.
// LAT_LONG_TARGET: the same estimate at the centres of a lat-long image (the bake's EXR files).
#include "../common/cube_map.glsl"
#include "../common/lat_long.glsl"
#include "../common/sampling.glsl"

layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;
layout(binding = 0) uniform samplerCube uEnvironmentMap;
#ifdef LAT_LONG_TARGET
layout(rgba32f, binding = 0) uniform writeonly image2D uTarget;
#else
layout(rgba32f, binding = 0) uniform writeonly imageCube uTarget;
#endif
struct PrefilterSample {
    vec4 directionLod; // xyz = L in the tangent frame, w = source LOD
    vec4 weight;       // x = the sample's share of the NdotL-weighted lobe
};
layout(std430, binding = 2) readonly buffer Samples { PrefilterSample samples[]; };
layout(location = 0) uniform int uSize;
layout(location = 1) uniform int uSampleCount;
layout(location = 2) uniform ivec2 uTargetSize;

void main()
{
#ifdef LAT_LONG_TARGET
    ivec2 id = ivec2(gl_GlobalInvocationID.xy);
    if (id.x >= uTargetSize.x || id.y >= uTargetSize.y)
        return;
    vec3 N = directionFromLatLong((vec2(id) + 0.5) / vec2(uTargetSize));
#else
    ivec3 id = ivec3(gl_GlobalInvocationID);
    if (id.x >= uSize || id.y >= uSize)
        return;
    vec3 N = normalize(cubeFaceDirection(id.z, (vec2(id.xy) + 0.5) / float(uSize)));
#endif
    vec3 T, B;
    orthonormalBasis(N, T, B);
    vec3 sum = vec3(0.0);
    float weight = 0.0;
    for (int i = 0; i < uSampleCount; ++i) {
        vec4 s = samples[i].directionLod;
        float w = samples[i].weight.x;
        vec3 L = T * s.x + B * s.y + N * s.z;
        sum += textureLod(uEnvironmentMap, L, s.w).rgb * w;
        weight += w;
    }
    imageStore(uTarget, id, vec4(sum / max(weight, 1e-20), 1.0));
}
