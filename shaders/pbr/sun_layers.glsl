// The split sun lighting the layered lobes (issue 22, docs/hdri-sun.md), compiled only under
// USE_SUN_LIGHT with MATERIAL_CLEARCOAT or MATERIAL_SHEEN. The coat's GGX lobe sees the disc as the
// base's specular does (sun_light.glsl's representative point, at the coat's alpha, about its own
// normal, with the reference's image-based k); the sheen's wide Charlie lobe from the disc's centre.
// Each returns the lobe's light before composeLayers(), which attenuates the base by the coat's albedo
// and the sheen's scaling as for every other light. C++ twin: renderer/math/sun_layers.h, same names.
#include "pbr/sun_light.glsl"
#include "pbr/layers.glsl"

// E f_coat (Nc.L) for the disc, white (composeLayers() multiplies by the coat factor).
vec3 sunClearcoatBrdfCosine(LayerInfo l, vec3 V)
{
    vec3 L = uSunDirection.xyz;
    float cosRadius = uSunDirection.w, sinRadius = uSunIrradiance.w;
    float alpha = l.clearcoatRoughness * l.clearcoatRoughness;
    vec3 R = reflect(-V, l.Nc);
    float spread = sunSpecularSpread(alpha, uSunShadowDepth.z, sinRadius, dot(R, L));
    vec3 Ls = normalize(mix(L, sunRepresentativeDirection(L, R, cosRadius, sinRadius), spread));
    float value = clearcoatBrdfCosine(l.clearcoatRoughness, smithKIbl(l.clearcoatRoughness), l.Nc, V, Ls) *
                  sunSpecularNormalisation(alpha, sinRadius, spread, clamp(dot(V, normalize(Ls + V)), 0.0, 1.0));
    return dot(l.Nc, L) > 0.0 ? value * uSunIrradiance.rgb : vec3(0.0);
}

// E sheenColor f_sheen (N.L) / max(E_sheen, 1) for the disc, from its centre (as sheenPunctual).
vec3 sunSheenBrdfCosine(LayerInfo l, vec3 N, vec3 V)
{
    return sheenPunctual(l, N, V, uSunDirection.xyz) * uSunIrradiance.rgb;
}
