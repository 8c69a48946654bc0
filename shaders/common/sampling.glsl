// Hammersley points and GGX importance sampling; renderer/math/sampling.h is the C++ twin.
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
vec3 importanceSampleGGX(vec2 xi, float alpha)
{
    float phi = TWO_PI * xi.y;
    float cos2 = (1.0 - xi.x) / (1.0 + (alpha - 1.0) * (alpha + 1.0) * xi.x);
    float cosTheta = sqrt(max(cos2, 0.0));
    float sinTheta = sqrt(max(1.0 - cos2, 0.0));
    return vec3(sinTheta * cos(phi), sinTheta * sin(phi), cosTheta);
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
