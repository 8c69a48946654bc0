#pragma once
// Shading by a sun of angular size (issue 22, docs/hdri-sun.md): a directional light whose radiance
// fills a disc of angular radius r around L with total irradiance E (math/sun_detection.h).
// Diffuse: the disc's centre (exact to 1 - cos r, 0.14 % at 3 degrees). Specular: a representative
// point (Karis 2013's sphere lights; Filament's sun): the direction of the disc closest to the mirror
// direction R, with GGX's peak renormalised for the disc's width. Where the lobe is wider than the
// disc the centre is right and the representative point is wrong (12 % RMS at roughness 0.9 under a
// 3-degree sun), and so it is in a narrow lobe's tail, far from the disc (the tail is nearly linear
// across it: 17 % RMS at roughness 0.1). So the point moves from the centre toward the nearest point by
// t = sin^2 r / (sin^2 r + (4 alpha)^2) * clamp(1 - (phi - r) / (4 alpha), 0, 1), phi the angle
// between R and L (the constants fitted against sunLightBrdfCosineReference over roughness 0.1 / 0.5 /
// 0.9, dielectric and metal, 0.5 and 3 degree discs, 96 x 96 normals: tests/math/test_sun_shading.cpp),
// and the peak renormalised so the highlight keeps the disc's energy (sunSpecularNormalisation).
// The BRDF is the reference mode's (CONVENTIONS.md's image-based G with k = alpha / 2, F with F90,
// the diffuse lobe weighted by 1 - F(VdotH)): the sun is a part of the environment the reference integrates.
// GLSL twin: shaders/pbr/sun_light.glsl, same names.

#include "math/brdf.h"

#include <glm/glm.hpp>

namespace lookbench::sun {

struct SunSurface {
    glm::dvec3 N{0.0, 0.0, 1.0};
    glm::dvec3 V{0.0, 0.0, 1.0};
    glm::dvec3 f0{0.04};
    glm::dvec3 f90{1.0};
    glm::dvec3 diffuseColor{0.5};
    double perceptualRoughness = 0.5;
    glm::dvec3 specularCompensation{1.0}; // the multiple-scattering factor of the specular lobe
};

// The direction inside the disc (centre L, cos r, sin r) nearest to R.
inline glm::dvec3 sunRepresentativeDirection(const glm::dvec3& L, const glm::dvec3& R, double cosRadius, double sinRadius)
{
    const double LdotR = glm::dot(L, R);
    if (LdotR >= cosRadius)
        return R;
    const glm::dvec3 s = R - LdotR * L;
    const double len2 = glm::dot(s, s);
    const glm::dvec3 t = len2 > 1e-24 ? s / std::sqrt(len2) : glm::dvec3(0.0);
    return glm::normalize(L * cosRadius + t * sinRadius);
}

// How far the specular point moves from the disc's centre toward R: 0 for a lobe much wider than
// the disc or for R far outside it (farther than 4 alpha beyond its rim), up to 1 for a narrow lobe
// with R at the disc. cosRL: dot(R, L).
inline double sunSpecularSpread(double alpha, double radius, double sinRadius, double cosRL)
{
    const double s2 = sinRadius * sinRadius, a4 = 16.0 * alpha * alpha;
    const double width = s2 > 0.0 ? s2 / (s2 + a4) : 0.0;
    const double beyond = std::acos(std::clamp(cosRL, -1.0, 1.0)) - radius;
    return width * std::clamp(1.0 - beyond / std::max(4.0 * alpha, 1e-12), 0.0, 1.0);
}

// GGX's peak scaled down so the highlight keeps the disc's energy (spread: sunSpecularSpread; VdotH at
// the representative point). In the small-angle limit, at normal incidence, the lobe evaluated toward
// the moved point is a GGX bump of width alpha / (1 - t) inside the disc and GGX's tail beyond its rim,
// whose integral is
//   r^2 / (4 alpha^2 + (1 - t)^2 r^2) + (t r / alpha) (pi/2 - atan S - S / (1 + S^2)) / 2 + 1 / (1 + S^2),
// S = (1 - t) r / (2 alpha); its inverse is the normalisation (t -> 1: Karis's (2 alpha / r)^2; t -> 0: 1).
// The disc covers 1 / (4 VdotH) times its solid angle in half vectors: r = sin r (VdotH)^-0.35 (the
// exponent fitted against sunLightBrdfCosineReference's hemispherical energy, 0 to 75 degrees).
// Karis's alpha' = alpha + t sin(r) / 2 in its place lost up to 38 % of a sharp highlight's energy.
inline double sunSpecularNormalisation(double alpha, double sinRadius, double spread, double VdotH)
{
    const double r = sinRadius * std::pow(std::clamp(VdotH, 1e-4, 1.0), -0.35), a = std::max(alpha, 1e-12);
    const double t = spread, S = (1.0 - t) * r / (2.0 * a);
    const double inside = r * r / (4.0 * a * a + (1.0 - t) * (1.0 - t) * r * r);
    const double tail = 0.5 * (t * r / a) * (0.5 * kPi - std::atan(S) - S / (1.0 + S * S));
    return 1.0 / (inside + tail + 1.0 / (1.0 + S * S));
}

// f(v, l) (N.l) of the reference's BRDF for one light direction l, split into its two lobes.
inline void sunBrdfLobes(const SunSurface& s, const glm::dvec3& l, glm::dvec3& specular, glm::dvec3& diffuse)
{
    specular = diffuse = glm::dvec3(0.0);
    const double NdotL = glm::dot(s.N, l), NdotV = std::max(glm::dot(s.N, s.V), 1e-4);
    if (NdotL <= 0.0)
        return;
    const glm::dvec3 H = glm::normalize(l + s.V);
    const double NdotH = std::clamp(glm::dot(s.N, H), 0.0, 1.0), VdotH = std::clamp(glm::dot(s.V, H), 0.0, 1.0);
    const double alpha = s.perceptualRoughness * s.perceptualRoughness;
    const double f = std::pow(1.0 - VdotH, 5.0);
    const glm::dvec3 F = s.f0 + (s.f90 - s.f0) * f;
    const double k = brdf::smithKIbl(s.perceptualRoughness);
    specular = brdf::distributionGgx(NdotH, alpha) * brdf::geometrySmith(NdotV, NdotL, k) * F / (4.0 * NdotV) *
               s.specularCompensation;
    diffuse = (glm::dvec3(1.0) - F) * s.diffuseColor * (kInvPi * NdotL);
}

// The approximation: reflected radiance for unit irradiance E from a disc of radius r around L.
inline glm::dvec3 sunLightBrdfCosine(const SunSurface& s, const glm::dvec3& L, double angularRadius)
{
    const glm::dvec3 R = glm::reflect(-s.V, s.N);
    const double sinRadius = std::sin(angularRadius);
    const double alpha = s.perceptualRoughness * s.perceptualRoughness;
    const double spread = sunSpecularSpread(alpha, angularRadius, sinRadius, glm::dot(R, L));
    const glm::dvec3 nearest = sunRepresentativeDirection(L, R, std::cos(angularRadius), sinRadius);
    const glm::dvec3 Ls = glm::normalize(L + spread * (nearest - L));
    glm::dvec3 specular, diffuse, unused;
    sunBrdfLobes(s, Ls, specular, unused);
    sunBrdfLobes(s, L, unused, diffuse);
    const double VdotH = glm::dot(s.V, glm::normalize(Ls + s.V));
    // Below the horizon the centre decides (the GLSL twin selects the same way).
    return glm::dot(s.N, L) > 0.0 ? specular * sunSpecularNormalisation(alpha, sinRadius, spread, VdotH) + diffuse
                                  : glm::dvec3(0.0);
}

// The exact value: the BRDF averaged over the disc (uniform in solid angle), n x n stratified points.
inline glm::dvec3 sunLightBrdfCosineReference(const SunSurface& s, const glm::dvec3& L, double angularRadius, int n)
{
    const glm::dvec3 helper = std::abs(L.y) < 0.9 ? glm::dvec3(0, 1, 0) : glm::dvec3(1, 0, 0);
    const glm::dvec3 t = glm::normalize(glm::cross(helper, L)), b = glm::cross(L, t);
    const double cosRadius = std::cos(angularRadius);
    glm::dvec3 sum(0.0);
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const double cosTheta = 1.0 - (1.0 - cosRadius) * (j + 0.5) / n;
            const double sinTheta = std::sqrt(std::max(0.0, 1.0 - cosTheta * cosTheta));
            const double phi = kTwoPi * (i + 0.5) / n;
            const glm::dvec3 l = L * cosTheta + (t * std::cos(phi) + b * std::sin(phi)) * sinTheta;
            glm::dvec3 specular, diffuse;
            sunBrdfLobes(s, l, specular, diffuse);
            sum += specular + diffuse;
        }
    return sum / double(n * n);
}

} // namespace lookbench::sun
