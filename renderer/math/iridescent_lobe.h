#pragma once
// CPU twin of the real-time iridescent base (shaders/pbr/iridescence.glsl, same function names;
// docs/lobe-iridescence.md). glTF mixes the base's Fresnel with the film's:
//   F = mix(F_base, F_film, iridescenceFactor)
// for the specular lobe and for what it leaves to the diffuse (1 - F), on dielectric and metal bases
// alike. F_film is evaluated once per pixel at NdotV, as the Sample Viewer does (the reference mode
// evaluates it per sample at VdotH: what the approximation costs is measured there). The lights use
// it inside the punctual BRDF; the environment uses it as the split-sum's Fresnel term at NdotV.

#include <glm/glm.hpp>

namespace lookbench::brdf {

struct IridescentSurface {
    glm::dvec3 f0{0.04};
    glm::dvec3 f90{1.0};                 // the specular weight (KHR_materials_specular), 1 on metal
    glm::dvec3 diffuseColor{0.0};
    double perceptualRoughness = 0.5;    // already clamped to the shading minimum
    glm::dvec3 specularCompensation{1.0}; // the punctual path's 1 + f0 (1 / Ess - 1)
    double factor = 0.0;                 // iridescenceFactor times its texture's R
    double filmIor = 1.3;
    double thicknessNm = 400.0;          // iridescenceThickness() of the range and the texture's G
};

// The film's Fresnel over this base at cosTheta: evalIridescence with air outside and the base's F0
// with the specular weight divided out (the film sits on the unweighted interface), weighted again
// after, as the Sample Viewer scales it by specularWeight.
glm::dvec3 iridescenceFresnel(const glm::dvec3& f0, const glm::dvec3& f90, double filmIor, double thicknessNm,
                              double cosTheta);

// The film's share: glTF's factor, 0 on a film of zero thickness (no film at all, as the Sample Viewer).
double iridescenceWeight(double factor, double thicknessNm);

// The punctual BRDF times NdotL (punctual.glsl's Cook-Torrance: GGX D, Smith-Schlick with the direct
// k, the compensation on the specular) with F = mix(Schlick(VdotH, f0, f90), F_film(NdotV), weight).
glm::dvec3 iridescentPunctualBrdfCosine(const IridescentSurface& s, const glm::dvec3& N, const glm::dvec3& V,
                                        const glm::dvec3& L);

// The split-sum weights (multiscatter.glsl's SplitSumWeights) with the film: the scale's F0 is f0
// mixed with F_film's F0 (inverting Schlick at NdotV), F90 on the bias; with multiple scattering the
// average Fresnel takes the same mixed F0.
struct SplitSumWeights {
    glm::dvec3 specular{0.0};     // multiplies the prefiltered radiance
    glm::dvec3 dielectric{0.0};   // what reaches the diffuse lobe
    glm::dvec3 multiScatter{0.0}; // multiplies the irradiance
};
SplitSumWeights iridescentSplitSumWeights(const IridescentSurface& s, double NdotV, const glm::dvec2& lut,
                                          bool multiScatter);

} // namespace lookbench::brdf
