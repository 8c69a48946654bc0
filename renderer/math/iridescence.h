#pragma once
// CPU reference of the thin-film Fresnel (KHR_materials_iridescence, docs/lobe-iridescence.md), in
// double precision for the tests. GLSL twin: shaders/common/iridescence.glsl (same function names);
// shaders/pbr/iridescence.glsl mixes it into the real-time lobe, the reference mode's estimator per sample.
//
// Belcour & Barla 2017, "A Practical Extension to Microfacet Theory for the Modeling of Varying
// Iridescence", as the glTF extension's appendix and the Khronos Sample Viewer evaluate it: air (IOR 1)
// over a film of IOR eta2 and thickness d (nm) over the base, whose IOR comes from its F0 per channel.
// Each interface's reflectance is Schlick's; the Airy series of the film's internal bounces is summed
// in closed form for its mean (m = 0) and its first two harmonics (m = 1, 2), each harmonic integrated
// against the CIE XYZ sensitivities by their Gaussian Fourier fit, then XYZ -> linear Rec.709:
//   R = C0 + sum_m Cm 2 S(m OPD, m phi),  OPD = 2 eta2 d cos(theta2)
//   C0 = R12 + T121^2 R23 / (1 - R12 R23),  Cm = (T121^2 R23 / (1 - R12 R23) - T121) (R12 R23)^(m/2)
// The film's IOR fades to the outside's as d goes to 0 (smoothstep over 0..30 nm). Head-on that leaves the
// base's Fresnel (to 0.008); toward grazing Schlick's R12 of F0 = 0 still rises as (1 - cos)^5, so the
// lobe gives a film of zero thickness no weight at all (iridescenceWeight, as the Sample Viewer does).

#include <glm/glm.hpp>

namespace lookbench::brdf {

// Below this thickness (nm) the film's IOR blends toward the outside medium's (the Sample Viewer's 30 nm).
constexpr double kIridescenceFadeThickness = 30.0;

// The thin-film Fresnel, linear Rec.709 RGB, each channel clamped to [0, 1]: the Sample Viewer clamps the
// out-of-gamut negatives; saturated films also reach above 1 in Rec.709 (1.15 in red measured), which a
// reflectance cannot, so those are clamped too (the one deviation, docs/lobe-iridescence.md). outsideIor: the medium above (1, air); filmIor: the film's; cosTheta1: the cosine
// between the view (or half) vector and the normal; thicknessNm: the film's thickness; baseF0: the
// base's normal-incidence reflectance (its IOR per channel, clamped below 1 so a perfect mirror stays finite).
glm::dvec3 evalIridescence(double outsideIor, double filmIor, double cosTheta1, double thicknessNm,
                           const glm::dvec3& baseF0);

// The CIE XYZ sensitivities' Fourier transform at optical path difference opdNm (nm) with phase shift
// `shift` per X, Y, Z component, converted to linear Rec.709. At OPD 0 and no shift XYZ is (1, 1, 1) to
// the fit's 1e-3, the equal-energy white, which Rec.709 reads as (1.205, 0.948, 0.909).
glm::dvec3 evalSensitivity(double opdNm, const glm::dvec3& shift);

// glTF's thickness: the thickness texture's G channel (1 without one) interpolates minimum..maximum.
inline double iridescenceThickness(double minimumNm, double maximumNm, double textureG = 1.0)
{
    return minimumNm + (maximumNm - minimumNm) * textureG;
}

// F0 from a Fresnel value F at cosTheta by inverting Schlick (F = F0 + (F90 - F0) (1 - cos)^5): the Sample
// Viewer's Schlick_to_F0 with a free F90, which gives the split sum its iridescent F0.
glm::dvec3 schlickToF0(const glm::dvec3& f, const glm::dvec3& f90, double cosTheta);

} // namespace lookbench::brdf
