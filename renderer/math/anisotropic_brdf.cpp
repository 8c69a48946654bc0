#include "math/anisotropic_brdf.h"

#include "math/brdf.h"
#include "math/constants.h"
#include "math/layered_brdf.h"
#include "math/sampling.h"

#include <algorithm>
#include <cmath>

namespace lookbench::brdf {
namespace {

glm::dvec3 anyPerpendicular(const glm::dvec3& n)
{
    return glm::normalize(std::abs(n.y) < 0.99 ? glm::cross(glm::dvec3(0, 1, 0), n) : glm::cross(glm::dvec3(1, 0, 0), n));
}

} // namespace

AnisotropicAlphas anisotropicAlphas(double alpha, double strength)
{
    const double s = std::clamp(strength, 0.0, 1.0);
    return {alpha + (1.0 - alpha) * s * s, alpha};
}

double distributionGgxAnisotropic(double NdotH, double TdotH, double BdotH, double at, double ab)
{
    // 1 / (pi at ab d^2), d = (TdotH / at)^2 + (BdotH / ab)^2 + NdotH^2, written as the Sample Viewer
    // does (a2 = at ab, w2 = a2 / |f|^2): no division by a tiny alpha squared.
    const double a2 = at * ab;
    const glm::dvec3 f(ab * TdotH, at * BdotH, a2 * NdotH);
    const double w2 = a2 / std::max(glm::dot(f, f), 1e-300);
    return a2 * w2 * w2 / kPi;
}

double visibilityGgxAnisotropic(double NdotL, double NdotV, double TdotV, double BdotV, double TdotL, double BdotL,
                                double at, double ab)
{
    const double ggxV = NdotL * glm::length(glm::dvec3(at * TdotV, ab * BdotV, NdotV));
    const double ggxL = NdotV * glm::length(glm::dvec3(at * TdotL, ab * BdotL, NdotL));
    return 0.5 / std::max(ggxV + ggxL, 1e-300);
}

double smithG1GgxAnisotropic(double NdotV, double TdotV, double BdotV, double at, double ab)
{
    return 2.0 * NdotV / (NdotV + glm::length(glm::dvec3(at * TdotV, ab * BdotV, NdotV)));
}

AnisotropicFrame anisotropicFrame(const glm::dvec3& N, const glm::dvec3& tangent, const glm::dvec3& bitangent,
                                  double rotation, const glm::dvec2& direction)
{
    const double len = glm::length(direction);
    const glm::dvec2 d = len > 1e-6 && std::isfinite(len) ? direction / len : glm::dvec2(1.0, 0.0);
    const double c = std::cos(rotation), s = std::sin(rotation);
    const glm::dvec2 r(c * d.x - s * d.y, s * d.x + c * d.y);
    glm::dvec3 T = r.x * tangent + r.y * bitangent;
    T -= N * glm::dot(N, T);
    const double lenT = glm::length(T);
    AnisotropicFrame f;
    f.N = N;
    f.T = lenT > 1e-6 && std::isfinite(lenT) ? T / lenT : anyPerpendicular(N);
    f.B = glm::cross(N, f.T);
    return f;
}

glm::dvec3 anisotropicBentNormal(const AnisotropicFrame& f, const glm::dvec3& V, double strength,
                                 double perceptualRoughness)
{
    const glm::dvec3 anisotropicTangent = glm::cross(f.B, V);
    const glm::dvec3 anisotropicNormal = glm::cross(anisotropicTangent, f.B);
    const double bend = 1.0 - strength * (1.0 - perceptualRoughness);
    const double w = bend * bend * bend * bend;
    const glm::dvec3 bent = anisotropicNormal * (1.0 - w) + f.N * w;
    const double len = glm::length(bent);
    return len > 1e-9 ? bent / len : f.N;
}

double anisotropicLutRoughness(double alpha, double strength)
{
    const AnisotropicAlphas a = anisotropicAlphas(alpha, strength);
    return std::sqrt(0.5 * (a.t + a.b));
}

glm::dvec3 anisotropicPunctualBrdfCosine(const AnisotropicSurface& s, const glm::dvec3& V, const glm::dvec3& L)
{
    const AnisotropicFrame& f = s.frame;
    const double NdotL = glm::dot(f.N, L);
    if (NdotL <= 0.0)
        return glm::dvec3(0.0);
    const double NdotV = std::clamp(glm::dot(f.N, V), 1e-4, 1.0);
    const glm::dvec3 H = glm::normalize(L + V);
    const double VdotH = std::clamp(glm::dot(V, H), 0.0, 1.0);
    const double alpha = s.base.perceptualRoughness * s.base.perceptualRoughness;
    const AnisotropicAlphas a = anisotropicAlphas(alpha, s.strength);
    const double D = distributionGgxAnisotropic(glm::dot(f.N, H), glm::dot(f.T, H), glm::dot(f.B, H), a.t, a.b);
    const double Vis = visibilityGgxAnisotropic(NdotL, NdotV, glm::dot(f.T, V), glm::dot(f.B, V), glm::dot(f.T, L),
                                                glm::dot(f.B, L), a.t, a.b);
    const glm::dvec3 F = fresnelSchlick90(VdotH, s.base.f0, s.f90);
    const glm::dvec3 diffuse = s.base.diffuseColor * (kInvPi * NdotL);
    return F * (D * Vis * NdotL * s.base.specularCompensation - diffuse) + diffuse;
}

glm::dvec3 sampleGgxVisibleNormalAnisotropic(const glm::dvec3& ve, double at, double ab, const glm::dvec2& xi)
{
    const glm::dvec3 vh = glm::normalize(glm::dvec3(at * ve.x, ab * ve.y, ve.z));
    const double lensq = vh.x * vh.x + vh.y * vh.y;
    const glm::dvec3 t1 = lensq > 0.0 ? glm::dvec3(-vh.y, vh.x, 0.0) / std::sqrt(lensq) : glm::dvec3(1.0, 0.0, 0.0);
    const glm::dvec3 t2 = glm::cross(vh, t1);
    const double r = std::sqrt(xi.x), phi = kTwoPi * xi.y;
    const double p1 = r * std::cos(phi);
    double p2 = r * std::sin(phi);
    const double sh = 0.5 * (1.0 + vh.z);
    p2 = (1.0 - sh) * std::sqrt(std::max(1.0 - p1 * p1, 0.0)) + sh * p2;
    const glm::dvec3 nh = p1 * t1 + p2 * t2 + std::sqrt(std::max(0.0, 1.0 - p1 * p1 - p2 * p2)) * vh;
    return glm::normalize(glm::dvec3(at * nh.x, ab * nh.y, std::max(0.0, nh.z)));
}

double anisotropicSpecularAlbedo(const glm::dvec3& ve, double at, double ab, unsigned samples)
{
    double sum = 0.0;
    const double g1 = smithG1GgxAnisotropic(ve.z, ve.x, ve.y, at, ab);
    for (unsigned i = 0; i < samples; ++i) {
        const glm::dvec3 h = sampleGgxVisibleNormalAnisotropic(ve, at, ab, sampling::hammersley(i, samples));
        const glm::dvec3 l = 2.0 * glm::dot(ve, h) * h - ve;
        if (l.z <= 0.0)
            continue;
        // f cos / pdf = D V 4 l.z ve.z ... = G2 / G1 with V = G2 / (4 NdotL NdotV).
        const double G2 = visibilityGgxAnisotropic(l.z, ve.z, ve.x, ve.y, l.x, l.y, at, ab) * 4.0 * l.z * ve.z;
        sum += G2 / g1;
    }
    return sum / samples;
}

glm::dvec3 anisotropicFurnaceAlbedo(const AnisotropicSurface& s, const glm::dvec3& ve, unsigned samples)
{
    const double alpha = s.base.perceptualRoughness * s.base.perceptualRoughness;
    const AnisotropicAlphas a = anisotropicAlphas(alpha, s.strength);
    const double g1 = smithG1GgxAnisotropic(ve.z, ve.x, ve.y, a.t, a.b);
    glm::dvec3 specular(0.0), diffuse(0.0);
    for (unsigned i = 0; i < samples; ++i) {
        const glm::dvec2 xi = sampling::hammersley(i, samples);
        const glm::dvec3 h = sampleGgxVisibleNormalAnisotropic(ve, a.t, a.b, xi);
        const glm::dvec3 l = 2.0 * glm::dot(ve, h) * h - ve;
        if (l.z > 0.0) {
            const double G2 = visibilityGgxAnisotropic(l.z, ve.z, ve.x, ve.y, l.x, l.y, a.t, a.b) * 4.0 * l.z * ve.z;
            specular += fresnelSchlick90(std::clamp(glm::dot(ve, h), 0.0, 1.0), s.base.f0, s.f90) * (G2 / g1);
        }
        // Diffuse by cosine sampling: weight (1 - F(VdotH)) diffuseColor.
        const glm::dvec3 lc = reference::cosineSampleHemisphere(xi);
        const glm::dvec3 hc = glm::normalize(lc + ve);
        diffuse += glm::dvec3(1.0) - fresnelSchlick90(std::clamp(glm::dot(ve, hc), 0.0, 1.0), s.base.f0, s.f90);
    }
    return (specular * s.base.specularCompensation + diffuse * s.base.diffuseColor) / double(samples);
}

} // namespace lookbench::brdf
