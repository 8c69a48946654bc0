// Real-time point-light shadows (issue 22, USE_POINT_SHADOWS): one perspective shadow map around the
// casters (render/shadow_frustum.h says why not a cube), soft edges by PCSS (Fernando 2005): a
// blocker search gives the mean blocker depth dB, the penumbra of a light disc of radius rL at a
// receiver at dR is rL (dR - dB) / dB in world units (so edges widen with the distance from the
// caster), filtered by bilinear PCF over a 16-tap Poisson disc of that radius.
// Bias: slope-scaled polygon offset in the caster pass plus a normal offset of the receiver that
// grows with the light's angle to the surface (0.5 texel at normal incidence, 2 at grazing light, in
// world units at the receiver's depth): no acne and no visible peter-panning at grazing light
// (tests/renderer/test_point_shadows.cpp).
#include "pbr/shadow_uniforms.glsl"

layout(binding = 11) uniform sampler2DShadow uShadowCompare;
layout(binding = 10) uniform sampler2D uShadowDepth;

const vec2 kShadowPoisson[16] = vec2[](
    vec2(-0.94201624, -0.39906216), vec2(0.94558609, -0.76890725), vec2(-0.09418410, -0.92938870),
    vec2(0.34495938, 0.29387760), vec2(-0.91588581, 0.45771432), vec2(-0.81544232, -0.87912464),
    vec2(-0.38277543, 0.27676845), vec2(0.97484398, 0.75648379), vec2(0.44323325, -0.97511554),
    vec2(0.53742981, -0.47373420), vec2(-0.26496911, -0.41893023), vec2(0.79197514, 0.19090188),
    vec2(-0.24188840, 0.99706507), vec2(-0.81409955, 0.91437590), vec2(0.19984126, 0.78641367),
    vec2(0.14383161, -0.14100790));

// Depth-buffer value [0, 1] of the map -> distance along the light's view axis.
float shadowLinearDepth(float z)
{
    float n = uShadowFrustum.x, f = uShadowFrustum.y;
    return n * f / (f - z * (f - n));
}

// The triangle's normal from the position's derivatives, turned to the side of the shading normal N.
vec3 shadowGeometricNormal(vec3 worldPosition, vec3 N)
{
    vec3 g = cross(dFdx(worldPosition), dFdy(worldPosition));
    float len2 = dot(g, g);
    vec3 Ng = len2 > 1e-30 ? g * inversesqrt(len2) : N;
    return dot(Ng, N) < 0.0 ? -Ng : Ng;
}

// 1 lit, 0 in shadow. Ng: the surface's geometric normal (facing the viewer's side), L: toward the light.
float pointShadow(vec3 worldPosition, vec3 Ng, vec3 L)
{
    if (uShadowFrustum.w == 0.0)
        return 1.0;
    float NdotL = clamp(dot(Ng, L), 0.0, 1.0);
    // A texel's world size at the receiver's distance; the offset grows as the light grazes.
    vec4 centre = uShadowViewProjection * vec4(worldPosition, 1.0);
    float texelWorld = 2.0 * uShadowMap.y * max(centre.w, 0.0) * uShadowMap.x;
    // A floor of a third of it at normal incidence: there the slope bias is nil and the float depth
    // of receiver and caster differ by rounding (measured: 35 acne pixels on a model's floor without).
    vec3 offsetPosition = worldPosition + Ng * (texelWorld * uShadowMap.z * (0.33 + sqrt(1.0 - NdotL * NdotL)));
    vec4 clip = uShadowViewProjection * vec4(offsetPosition, 1.0);
    if (clip.w <= 0.0)
        return 1.0; // behind the light: the casters are all in front of it
    vec3 ndc = clip.xyz / clip.w;
    vec2 uv = ndc.xy * 0.5 + 0.5;
    // Outside the map no caster lies toward the light (the frustum holds them all): lit, no taps.
    // Most ground pixels of a frame are here.
    if (any(lessThan(uv, vec2(-0.1))) || any(greaterThan(uv, vec2(1.1))))
        return 1.0;
    // Beyond the far plane is behind every caster: compare at the far depth.
    float zRef = min(ndc.z * 0.5 + 0.5, 1.0);
    float dR = clip.w;
    float rL = uShadowFrustum.z;
    float uvPerWorld = 1.0 / (2.0 * uShadowMap.y * dR); // at the receiver's depth
    // Per-pixel rotation of the disc (interleaved gradient noise, Jimenez 2014): banding becomes grain
    // inside penumbrae; fully lit and fully shadowed pixels get the same value from every tap.
    float angle = 6.2831853 * fract(52.9829189 * fract(dot(gl_FragCoord.xy, vec2(0.06711056, 0.00583715))));
    mat2 rotation = mat2(cos(angle), sin(angle), -sin(angle), cos(angle));

    // Blocker search over the region of the map the light disc can see the receiver through.
    float searchUv = clamp(rL * (dR - uShadowFrustum.x) / dR * uvPerWorld * dR / uShadowFrustum.x, 2.0 * uShadowMap.x, 0.1);
    float blockers = 0.0, blockerDepth = 0.0;
    for (int i = 0; i < 16; ++i) {
        float z = textureLod(uShadowDepth, uv + rotation * kShadowPoisson[i] * searchUv, 0.0).r;
        if (z < zRef) {
            blockers += 1.0;
            blockerDepth += shadowLinearDepth(z);
        }
    }
    if (blockers == 0.0)
        return 1.0;
    float dB = blockerDepth / blockers;
    float filterUv = max(rL * max(dR - dB, 0.0) / dB * uvPerWorld, 1.5 * uShadowMap.x);
    float lit = 0.0;
    for (int i = 0; i < 16; ++i)
        lit += texture(uShadowCompare, vec3(uv + rotation * kShadowPoisson[i] * filterUv, zRef));
    return lit / 16.0;
}
