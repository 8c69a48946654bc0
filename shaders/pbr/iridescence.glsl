// KHR_materials_iridescence's real-time lobe (docs/lobe-iridescence.md), compiled only under
// MATERIAL_IRIDESCENCE: the thin-film Fresnel over the base, once per pixel at NdotV, mixed into the
// base's Fresnel by the factor (glTF's mix(F_base, F_film, iridescenceFactor)): inside the punctual
// BRDF (punctual.glsl, anisotropy.glsl) and as the split-sum's Fresnel for the environment.
// C++ twins: renderer/math/iridescent_lobe.h (iridescenceFresnel, iridescentSplitSumWeights).
#include "common/iridescence.glsl"
#include "pbr/material_info.glsl"
#include "pbr/multiscatter.glsl"

// Fills m.iridescenceFresnel once the shading normal's NdotV is known.
MaterialInfo withIridescence(MaterialInfo m, float NdotV)
{
    m.iridescenceFresnel = iridescenceFresnel(m.f0, m.f90, m.iridescenceIor, m.iridescenceThickness, NdotV);
    return m;
}

// splitSumWeights() with the film: F0 mixed with the film's, the F0 for which Schlick at NdotV gives
// F_film(NdotV), in the scale and in the multiple scattering's average Fresnel (the Sample Viewer's
// split sum with iridescence, less its roughness-aware Fresnel: multiscatter.glsl says why).
SplitSumWeights iridescentSplitSumWeights(MaterialInfo m, float NdotV, vec2 lut)
{
    vec3 mixedF0 = mix(m.f0, clamp(schlickToF0(m.iridescenceFresnel, m.f90, NdotV), 0.0, 1.0), m.iridescenceFactor);
    vec3 FssEss = mixedF0 * lut.x + m.f90 * lut.y;
    SplitSumWeights w;
    w.specular = FssEss;
#ifdef USE_MULTISCATTER
    float Ems = 1.0 - (lut.x + lut.y);
    vec3 Favg = mixedF0 + (m.f90 - mixedF0) / 21.0;
    vec3 FmsEms = Ems * FssEss * Favg / (1.0 - Favg * Ems);
    w.multiScatter = FmsEms;
    w.dielectric = 1.0 - FssEss - FmsEms;
#else
    w.multiScatter = vec3(0.0);
    w.dielectric = 1.0 - FssEss;
#endif
    return w;
}
