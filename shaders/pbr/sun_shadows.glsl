// The sun's shadow (issue 22, USE_SUN_SHADOWS): one orthographic depth map along the sun's direction
// around the casters (render/sun_shadow_frustum.h), soft by the sun's angular size with PCSS
// (Fernando 2005) for a directional light: a blocker search gives the mean blocker depth dB, and a
// disc of angular radius r makes a penumbra of (dR - dB) tan(r) either side of the edge at a receiver
// at depth dR, filtered by bilinear PCF over a 16-tap Poisson disc of that radius (at least 1.5 texels).
// Bias: the caster pass's slope-scaled polygon offset and a receiver normal offset growing with the
// light's angle to the surface, as the point light's (shadows.glsl).
#include "pbr/sun_uniforms.glsl"

layout(binding = 25) uniform sampler2DShadow uSunShadowCompare;
layout(binding = 26) uniform sampler2D uSunShadowDepthMap;

const vec2 kSunShadowPoisson[16] = vec2[](
    vec2(-0.94201624, -0.39906216), vec2(0.94558609, -0.76890725), vec2(-0.09418410, -0.92938870),
    vec2(0.34495938, 0.29387760), vec2(-0.91588581, 0.45771432), vec2(-0.81544232, -0.87912464),
    vec2(-0.38277543, 0.27676845), vec2(0.97484398, 0.75648379), vec2(0.44323325, -0.97511554),
    vec2(0.53742981, -0.47373420), vec2(-0.26496911, -0.41893023), vec2(0.79197514, 0.19090188),
    vec2(-0.24188840, 0.99706507), vec2(-0.81409955, 0.91437590), vec2(0.19984126, 0.78641367),
    vec2(0.14383161, -0.14100790));

// The triangle's normal from the position's derivatives, turned to the side of the shading normal N.
vec3 sunShadowGeometricNormal(vec3 worldPosition, vec3 N)
{
    vec3 g = cross(dFdx(worldPosition), dFdy(worldPosition));
    float len2 = dot(g, g);
    vec3 Ng = len2 > 1e-30 ? g * inversesqrt(len2) : N;
    return dot(Ng, N) < 0.0 ? -Ng : Ng;
}

// 1 lit, 0 in the sun's shadow.
float sunShadow(vec3 worldPosition, vec3 Ng)
{
    if (uSunShadow.w == 0.0)
        return 1.0;
    vec3 L = uSunDirection.xyz;
    float NdotL = clamp(dot(Ng, L), 0.0, 1.0);
    vec3 offsetPosition = worldPosition + Ng * (uSunShadowDepth.y * (0.33 + sqrt(1.0 - NdotL * NdotL)));
    vec3 ndc = (uSunShadowViewProjection * vec4(offsetPosition, 1.0)).xyz;
    vec2 uv = ndc.xy * 0.5 + 0.5;
    // Outside the map no caster lies toward the sun: lit, no taps.
    if (any(lessThan(uv, vec2(0.0))) || any(greaterThan(uv, vec2(1.0))))
        return 1.0;
    // In front of the near plane nothing casts; beyond the far plane is behind every caster.
    float zRef = ndc.z * 0.5 + 0.5;
    if (zRef <= 0.0)
        return 1.0;
    zRef = min(zRef, 1.0);
    float depthRange = uSunShadowDepth.x, uvPerWorld = uSunShadow.y, tanRadius = uSunShadow.z;
    float texel = uSunShadow.x;
    float angle = 6.2831853 * fract(52.9829189 * fract(dot(gl_FragCoord.xy, vec2(0.06711056, 0.00583715))));
    mat2 rotation = mat2(cos(angle), sin(angle), -sin(angle), cos(angle));
    // Blocker search over what the disc can see the receiver through (a caster at the near plane).
    float searchUv = clamp(zRef * depthRange * tanRadius * uvPerWorld, 2.0 * texel, 0.1);
    float blockers = 0.0, blockerDepth = 0.0;
    for (int i = 0; i < 16; ++i) {
        float z = textureLod(uSunShadowDepthMap, uv + rotation * kSunShadowPoisson[i] * searchUv, 0.0).r;
        if (z < zRef) {
            blockers += 1.0;
            blockerDepth += z;
        }
    }
    if (blockers == 0.0)
        return 1.0;
    float dB = blockerDepth / blockers;
    float filterUv = max((zRef - dB) * depthRange * tanRadius * uvPerWorld, 1.5 * texel);
    float lit = 0.0;
    for (int i = 0; i < 16; ++i)
        lit += texture(uSunShadowCompare, vec3(uv + rotation * kSunShadowPoisson[i] * filterUv, zRef));
    return lit / 16.0;
}
