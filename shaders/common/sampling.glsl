// Hammersley points and GGX importance sampling. C++ twin: renderer/math/sampling.h, same function names.
#include "constants.glsl"

float radicalInverse(uint bits)
{
    bits = (bits << 16u) | (bits >> 16u);
    bits = ((bits & 0x55555555u) << 1u) | ((bits & 0xAAAAAAAAu) >> 1u);
    bits = ((bits & 0x33333333u) << 2u) | ((bits & 0xCCCCCCCCu) >> 2u);
    bits = ((bits & 0x0F0F0F0Fu) << 4u) | ((bits & 0xF0F0F0F0u) >> 4u);
    bits = ((bits & 0x00FF00FFu) << 8u) | ((bits & 0xFF00FF00u) >> 8u);
    return float(bits) * 2.3283064365386963e-10;
}

vec2 hammersley(uint i, uint n)
{
    return vec2((float(i) + 0.5) / float(n), radicalInverse(i));
}

// GGX half vector around +Z; pdf over half vectors = D(h) cos(theta_h).
vec3 importanceSampleGgx(vec2 xi, float alpha)
{
    float phi = TWO_PI * xi.y;
    float cos2 = (1.0 - xi.x) / (1.0 + (alpha - 1.0) * (alpha + 1.0) * xi.x);
    float cosTheta = sqrt(max(cos2, 0.0));
    float sinTheta = sqrt(max(1.0 - cos2, 0.0));
    return vec3(sinTheta * cos(phi), sinTheta * sin(phi), cosTheta);
}

// A GGX visible normal around +Z for the tangent-space view ve (Heitz 2018, "Sampling the GGX
// Distribution of Visible Normals"); pdf over half vectors = G1(v) max(0, v.h) D(h) / v.z. The BRDF
// LUT and the reference mode both sample with it; renderer/math/brdf_lut_reference.h is the twin.
vec3 sampleGgxVisibleNormal(vec3 ve, float alpha, vec2 xi)
{
    vec3 vh = normalize(vec3(alpha * ve.x, alpha * ve.y, ve.z));
    float lensq = vh.x * vh.x + vh.y * vh.y;
    vec3 t1 = lensq > 0.0 ? vec3(-vh.y, vh.x, 0.0) * inversesqrt(lensq) : vec3(1.0, 0.0, 0.0);
    vec3 t2 = cross(vh, t1);
    float r = sqrt(xi.x);
    float phi = TWO_PI * xi.y;
    float p1 = r * cos(phi);
    float p2 = r * sin(phi);
    float s = 0.5 * (1.0 + vh.z);
    p2 = (1.0 - s) * sqrt(max(1.0 - p1 * p1, 0.0)) + s * p2;
    vec3 nh = p1 * t1 + p2 * t2 + sqrt(max(0.0, 1.0 - p1 * p1 - p2 * p2)) * vh;
    return normalize(vec3(alpha * nh.x, alpha * nh.y, max(0.0, nh.z)));
}

// Orthonormal basis around unit n (Duff et al. 2017): no singularity at n = +-Y.
void orthonormalBasis(vec3 n, out vec3 t, out vec3 b)
{
    float s = n.z >= 0.0 ? 1.0 : -1.0;
    float a = -1.0 / (s + n.z);
    float c = n.x * n.y * a;
    t = vec3(1.0 + s * n.x * n.x * a, s * c, -s * n.x);
    b = vec3(c, s + n.y * n.y * a, -n.y);
}
