#include "math/layered_brdf.h"

#include "math/brdf.h"
#include "math/brdf_lut_reference.h"
#include "math/constants.h"
#include "math/sampling.h"
#include "math/sheen_dominant_direction.h"

#include <algorithm>
#include <cmath>

namespace lookbench::brdf {
namespace {

double maxComponent(const glm::dvec3& c) { return std::max({c.r, c.g, c.b}); }

// The base's reference BRDF (reference::referenceBrdfCosine) with Fresnel's F90 free.
glm::dvec3 baseBrdfCosine(const LayeredSurface& s, const glm::dvec3& N, const glm::dvec3& V, const glm::dvec3& L)
{
    const double NdotL = glm::dot(N, L);
    if (NdotL <= 0.0)
        return glm::dvec3(0.0);
    const double NdotV = std::clamp(glm::dot(N, V), 1e-4, 1.0);
    const glm::dvec3 H = glm::normalize(L + V);
    const double NdotH = std::clamp(glm::dot(N, H), 0.0, 1.0);
    const double VdotH = std::clamp(glm::dot(V, H), 0.0, 1.0);
    const double r = s.base.perceptualRoughness;
    const double D = distributionGgx(NdotH, r * r);
    const double G = geometrySmith(NdotV, NdotL, smithKIbl(r));
    const glm::dvec3 F = fresnelSchlick90(VdotH, s.base.f0, s.f90);
    const glm::dvec3 specular = D * G * F / (4.0 * NdotV * NdotL) * s.base.specularCompensation;
    const glm::dvec3 diffuse = (glm::dvec3(1.0) - F) * s.base.diffuseColor * kInvPi;
    return (specular + diffuse) * NdotL;
}

} // namespace

DielectricSpecular dielectricSpecular(double ior, double weight, const glm::dvec3& color)
{
    const double n = std::max(ior, 1.0);
    const double r0 = (n - 1.0) / (n + 1.0);
    DielectricSpecular d;
    d.f0 = glm::min(glm::dvec3(r0 * r0) * color, glm::dvec3(1.0)) * weight;
    d.f90 = weight;
    return d;
}

glm::dvec3 fresnelSchlick90(double cosTheta, const glm::dvec3& F0, const glm::dvec3& F90)
{
    const double f = std::pow(std::clamp(1.0 - cosTheta, 0.0, 1.0), 5.0);
    return F0 + (F90 - F0) * f;
}

double distributionCharlie(double NdotH, double alpha)
{
    const double invAlpha = 1.0 / alpha;
    const double sin2 = std::max(1.0 - NdotH * NdotH, 0.0);
    return (2.0 + invAlpha) * std::pow(sin2, 0.5 * invAlpha) / kTwoPi;
}

double visibilityNeubelt(double NdotL, double NdotV)
{
    return 1.0 / (4.0 * (NdotL + NdotV - NdotL * NdotV));
}

double sheenBrdfCosine(double r, const glm::dvec3& N, const glm::dvec3& V, const glm::dvec3& L)
{
    const double NdotL = glm::dot(N, L);
    if (NdotL <= 0.0)
        return 0.0;
    const double NdotV = std::clamp(glm::dot(N, V), 1e-4, 1.0);
    const double rc = std::clamp(r, kMinSheenRoughness, 1.0);
    const double NdotH = std::clamp(glm::dot(N, glm::normalize(L + V)), 0.0, 1.0);
    return distributionCharlie(NdotH, rc * rc) * visibilityNeubelt(NdotL, NdotV) * NdotL;
}

namespace {
// The midpoint grid over (theta_L, phi_L in [0, pi]) of integrateSheenAlbedo, calling
// add(L, sheenBrdfCosine * solid angle) for each cell; the mirror half (phi in [pi, 2 pi]) is the
// caller's to double.
template <typename Add>
void forEachSheenCell(double NdotV, double r, int steps, Add&& add)
{
    const double mu = std::clamp(NdotV, 1e-4, 1.0);
    const glm::dvec3 N(0, 0, 1), V(std::sqrt(1.0 - mu * mu), 0.0, mu);
    steps = std::max(steps, 1);
    const double dTheta = 0.5 * kPi / steps, dPhi = kPi / steps;
    for (int i = 0; i < steps; ++i) {
        const double theta = (i + 0.5) * dTheta;
        for (int j = 0; j < steps; ++j) {
            const double phi = (j + 0.5) * dPhi;
            const glm::dvec3 L(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
            add(L, sheenBrdfCosine(r, N, V, L) * std::sin(theta) * dTheta * dPhi);
        }
    }
}
} // namespace

double integrateSheenAlbedo(double NdotV, double r, int steps)
{
    double sum = 0.0;
    forEachSheenCell(NdotV, r, steps, [&](const glm::dvec3&, double w) { sum += w; });
    return 2.0 * sum; // the lobe is symmetric about the plane of N and V
}

SheenMoments integrateSheenMoments(double NdotV, double r, int steps)
{
    double albedo = 0.0;
    glm::dvec3 centroid(0.0);
    forEachSheenCell(NdotV, r, steps, [&](const glm::dvec3& L, double w) {
        albedo += w;
        centroid += L * w;
    });
    // The mirror half doubles the albedo and x and z, and cancels y.
    return {2.0 * albedo, glm::dvec3(2.0 * centroid.x, 0.0, 2.0 * centroid.z)};
}

SheenLutTables computeSheenLutTables(int size, int steps)
{
    SheenLutTables t;
    t.albedo.resize(size_t(size) * size_t(size));
    t.directionSine.resize(t.albedo.size());
    forEachLutRowInParallel(size, [&](int y) {
        for (int x = 0; x < size; ++x) {
            const SheenMoments m = integrateSheenMoments(brdfLutNdotV(x, size), brdfLutRoughness(y, size), steps);
            const size_t i = size_t(y) * size_t(size) + size_t(x);
            t.albedo[i] = float(m.albedo);
            t.directionSine[i] = float(sheenDominantSine(m.centroid));
        }
    });
    return t;
}

double sampleSheenLut(const std::vector<float>& table, int size, double NdotV, double r)
{
    const auto axis = [size](double v, int* i0, int* i1) {
        const double p = std::clamp(v * size - 0.5, 0.0, double(size - 1));
        *i0 = int(std::floor(p));
        *i1 = std::min(*i0 + 1, size - 1);
        return p - *i0;
    };
    int x0, x1, y0, y1;
    const double fx = axis(NdotV, &x0, &x1), fy = axis(r, &y0, &y1);
    const auto at = [&](int x, int y) { return double(table[size_t(y) * size_t(size) + size_t(x)]); };
    return (at(x0, y0) * (1 - fx) + at(x1, y0) * fx) * (1 - fy) + (at(x0, y1) * (1 - fx) + at(x1, y1) * fx) * fy;
}

double clearcoatBrdfCosine(double perceptualRoughness, double k, const glm::dvec3& Nc, const glm::dvec3& V,
                           const glm::dvec3& L)
{
    const double NdotL = glm::dot(Nc, L);
    if (NdotL <= 0.0)
        return 0.0;
    const double NdotV = std::clamp(glm::dot(Nc, V), 1e-4, 1.0);
    const glm::dvec3 H = glm::normalize(L + V);
    const double NdotH = std::clamp(glm::dot(Nc, H), 0.0, 1.0);
    const double VdotH = std::clamp(glm::dot(V, H), 0.0, 1.0);
    const double D = distributionGgx(NdotH, perceptualRoughness * perceptualRoughness);
    const double F = fresnelSchlick(VdotH, glm::dvec3(kClearcoatF0)).x;
    return D * geometrySmith(NdotV, NdotL, k) * F / (4.0 * NdotV);
}

double clearcoatAlbedo(double NcdotV, double perceptualRoughness, unsigned samples)
{
    const glm::dvec2 ab = integrateBrdfLut(NcdotV, perceptualRoughness, samples);
    return kClearcoatF0 * ab.x + ab.y;
}

glm::dvec3 layeredBrdfCosine(const LayeredSurface& s, double sheenAlbedo, double coatAlbedo, const glm::dvec3& N,
                             const glm::dvec3& Nc, const glm::dvec3& V, const glm::dvec3& L)
{
    glm::dvec3 under = baseBrdfCosine(s, N, V, L);
    if (maxComponent(s.sheenColor) > 0.0) {
        const double scaling = std::max(1.0 - maxComponent(s.sheenColor) * std::min(sheenAlbedo, 1.0), 0.0);
        under = under * scaling +
                s.sheenColor * (sheenBrdfCosine(s.sheenRoughness, N, V, L) * sheenNormalisation(sheenAlbedo));
    }
    if (s.clearcoat <= 0.0)
        return under;
    const double r = s.clearcoatRoughness;
    return under * (1.0 - s.clearcoat * coatAlbedo) +
           glm::dvec3(s.clearcoat * clearcoatBrdfCosine(r, smithKIbl(r), Nc, V, L));
}

glm::dvec3 splitSumBaseAlbedo(const LayeredSurface& s, double NdotV)
{
    const double r = s.base.perceptualRoughness;
    const glm::dvec2 lut = integrateBrdfLut(NdotV, r, 1024);
    const glm::dvec3 f0 = s.base.f0, f90 = s.f90;
    const glm::dvec3 FssEss = f0 * lut.x + f90 * lut.y;
    const double Ems = 1.0 - (lut.x + lut.y);
    const glm::dvec3 Favg = f0 + (f90 - f0) / 21.0;
    const glm::dvec3 FmsEms = Ems * FssEss * Favg / (glm::dvec3(1.0) - Favg * Ems);
    return FssEss + FmsEms + (glm::dvec3(1.0) - FssEss - FmsEms) * s.base.diffuseColor;
}

glm::dvec3 layeredFurnaceAlbedo(const LayeredSurface& s, double NdotV, double sheenLutAlbedo, unsigned samples)
{
    const double mu = std::clamp(NdotV, 1e-4, 1.0);
    glm::dvec3 under = splitSumBaseAlbedo(s, mu);
    if (maxComponent(s.sheenColor) > 0.0) {
        const double trueSheen = integrateSheenAlbedo(mu, s.sheenRoughness, 256);
        const double scaling = std::max(1.0 - maxComponent(s.sheenColor) * std::min(sheenLutAlbedo, 1.0), 0.0);
        under = under * scaling + s.sheenColor * (trueSheen * sheenNormalisation(sheenLutAlbedo));
    }
    if (s.clearcoat <= 0.0)
        return under;
    // The coat lobe's own albedo by the independent estimator (GGX half vectors, not the visible
    // normals the table uses), so the balance is checked, not assumed.
    const double r = s.clearcoatRoughness;
    const glm::dvec2 ab = integrateBrdfLut(mu, r, samples, BrdfLutSampling::HalfVectors);
    const double coat = kClearcoatF0 * ab.x + ab.y;
    return under * (1.0 - s.clearcoat * clearcoatAlbedo(mu, r)) + glm::dvec3(s.clearcoat * coat);
}

} // namespace lookbench::brdf
