// Split-sum specular with multiple-scattering energy compensation
// (Fdez-Aguera 2019, "A Multiple-Scattering Microfacet Model for Real-Time Image-Based Lighting").
// `lut` is the BRDF LUT (A, B) at (NdotV, roughness). Returns the weights the prefiltered radiance
// and the irradiance (E/pi) are multiplied by; the diffuse lobe is diffuseColor * dielectric. With
// multiple scattering off, dielectric is the plain single-scatter complement 1 - FssEss.

struct SplitSumWeights {
    vec3 specular; // multiplies the prefiltered radiance
    vec3 dielectric;   // what the specular layer lets through to the diffuse / transmitted lobes
    vec3 multiScatter; // extra specular from multiple bounces, multiplies the irradiance
};

// f90: Schlick's grazing reflectance, 1 but under KHR_materials_specular (its B term is F90's weight).
// The scale and bias are the LUT's integral of Schlick's F0 (1 - Fc) + F90 Fc over the lobe, so
// F0 A + F90 B is the lobe's albedo as the reference integrates it (CONVENTIONS.md). The Sample
// Viewer's roughness-aware F0 + (max(1 - r, F0) - F0) (1 - NdotV)^5 in place of F0 counts the grazing
// Fresnel twice (docs/ibl.md, "The scale's Fresnel", measures it).
SplitSumWeights splitSumWeights(vec3 f0, vec3 f90, vec2 lut)
{
    vec3 FssEss = f0 * lut.x + f90 * lut.y;
    SplitSumWeights w;
    w.specular = FssEss;
#ifdef USE_MULTISCATTER
    float Ess = lut.x + lut.y;
    float Ems = 1.0 - Ess;
    vec3 Favg = f0 + (f90 - f0) / 21.0;
    vec3 FmsEms = Ems * FssEss * Favg / (1.0 - Favg * Ems);
    // Dielectric diffuse takes what single and multiple specular scattering left (energy conserving).
    w.multiScatter = FmsEms;
    w.dielectric = 1.0 - FssEss - FmsEms;
#else
    w.multiScatter = vec3(0.0);
    w.dielectric = 1.0 - FssEss;
#endif
    return w;
}

// Filament's energy compensation for direct lighting: scales single-scatter specular by
// 1 + f0 (1 / Ess - 1) so rough metals keep the energy multiple bounces would return.
vec3 directEnergyCompensation(vec3 f0, vec2 lut)
{
#ifdef USE_MULTISCATTER
    float Ess = max(lut.x + lut.y, 1e-4);
    return 1.0 + f0 * (1.0 / Ess - 1.0);
#else
    return vec3(1.0);
#endif
}
