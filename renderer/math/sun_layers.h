#pragma once
// The split sun lighting the layered lobes (issue 22, docs/hdri-sun.md): the clearcoat's GGX lobe about
// the coat's own normal Nc and the sheen's Charlie lobe, each times the sun's irradiance E, then stacked
// over the base's sun light by the same glTF layering as every other light (layered_brdf.h):
//   coat f_coat + (1 - coat E_coat(NcdotV)) (f_sheen + sheenScaling f_base).
// The coat is a GGX lobe like the base's specular, so it sees the disc the same way: from the
// representative point of sun_shading.h (the disc's point nearest the coat's mirror direction, moved
// from the centre by sunSpecularSpread at the coat's alpha, the peak renormalised). Its G is the
// image-based k = alpha / 2 the reference's coat uses (the sun is a part of the environment the
// reference integrates). The sheen (Charlie, alpha >= 0.07^2, a lobe spread over the whole hemisphere
// for the light direction) from the disc's centre.
// GLSL twin: shaders/pbr/sun_layers.glsl, same names.

#include "math/layered_brdf.h"
#include "math/sun_shading.h"

#include <glm/glm.hpp>

#include <algorithm>

namespace lookbench::sun {

// The coat lobe lit by a disc of unit irradiance (centre L, angular radius r) times NdotL, white.
inline double sunClearcoatBrdfCosine(double coatRoughness, const glm::dvec3& Nc, const glm::dvec3& V,
                                     const glm::dvec3& L, double angularRadius)
{
    if (glm::dot(Nc, L) <= 0.0)
        return 0.0; // below the coat's horizon the centre decides, as for the base
    const double alpha = coatRoughness * coatRoughness, sinRadius = std::sin(angularRadius);
    const glm::dvec3 R = glm::reflect(-V, Nc);
    const double spread = sunSpecularSpread(alpha, angularRadius, sinRadius, glm::dot(R, L));
    const glm::dvec3 nearest = sunRepresentativeDirection(L, R, std::cos(angularRadius), sinRadius);
    const glm::dvec3 Ls = glm::normalize(L + spread * (nearest - L));
    return brdf::clearcoatBrdfCosine(coatRoughness, brdf::smithKIbl(coatRoughness), Nc, V, Ls) *
           sunSpecularNormalisation(alpha, sinRadius, spread, glm::dot(V, glm::normalize(Ls + V)));
}

// The white sheen lobe lit by the disc, times NdotL: from its centre (before sheenNormalisation).
inline double sunSheenBrdfCosine(double sheenRoughness, const glm::dvec3& N, const glm::dvec3& V, const glm::dvec3& L)
{
    return brdf::sheenBrdfCosine(sheenRoughness, N, V, L);
}

// Exact values: each lobe averaged over the disc (uniform in solid angle), n x n stratified points.
template <typename Lobe>
auto averageOverSunDisc(const glm::dvec3& L, double angularRadius, int n, Lobe lobe) -> decltype(lobe(L))
{
    const glm::dvec3 helper = std::abs(L.y) < 0.9 ? glm::dvec3(0, 1, 0) : glm::dvec3(1, 0, 0);
    const glm::dvec3 t = glm::normalize(glm::cross(helper, L)), b = glm::cross(L, t);
    const double cosRadius = std::cos(angularRadius);
    decltype(lobe(L)) sum(0.0);
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const double cosTheta = 1.0 - (1.0 - cosRadius) * (j + 0.5) / n;
            const double sinTheta = std::sqrt(std::max(0.0, 1.0 - cosTheta * cosTheta));
            const double phi = kTwoPi * (i + 0.5) / n;
            sum += lobe(L * cosTheta + (t * std::cos(phi) + b * std::sin(phi)) * sinTheta);
        }
    return sum / double(n * n);
}

inline double sunClearcoatBrdfCosineReference(double coatRoughness, const glm::dvec3& Nc, const glm::dvec3& V,
                                              const glm::dvec3& L, double angularRadius, int n)
{
    const double k = brdf::smithKIbl(coatRoughness);
    return averageOverSunDisc(L, angularRadius, n, [&](const glm::dvec3& l) {
        return brdf::clearcoatBrdfCosine(coatRoughness, k, Nc, V, l);
    });
}

inline double sunSheenBrdfCosineReference(double sheenRoughness, const glm::dvec3& N, const glm::dvec3& V,
                                          const glm::dvec3& L, double angularRadius, int n)
{
    return averageOverSunDisc(L, angularRadius, n,
                              [&](const glm::dvec3& l) { return brdf::sheenBrdfCosine(sheenRoughness, N, V, l); });
}

// The base's sun light (sunLightBrdfCosine) for a layered surface.
inline glm::dvec3 sunBaseBrdfCosine(const brdf::LayeredSurface& s, const glm::dvec3& N, const glm::dvec3& V,
                                    const glm::dvec3& L, double angularRadius)
{
    SunSurface base;
    base.N = N;
    base.V = V;
    base.f0 = s.base.f0;
    base.f90 = s.f90;
    base.diffuseColor = s.base.diffuseColor;
    base.perceptualRoughness = s.base.perceptualRoughness;
    base.specularCompensation = s.base.specularCompensation;
    return sunLightBrdfCosine(base, L, angularRadius);
}

// What the layers leave of the light below them: sheenScaling (1 - coat E_coat).
inline double sunLayersTransmittance(const brdf::LayeredSurface& s, double sheenAlbedo, double coatAlbedo)
{
    const double sheenMax = std::max({s.sheenColor.r, s.sheenColor.g, s.sheenColor.b});
    const double sheenScaling = sheenMax > 0.0 ? std::max(1.0 - sheenMax * std::min(sheenAlbedo, 1.0), 0.0) : 1.0;
    return sheenScaling * (s.clearcoat > 0.0 ? 1.0 - s.clearcoat * coatAlbedo : 1.0);
}

// The whole layered stack under the disc, as pbr.frag.glsl composes it: the base's sun light, the
// sheen and coat lobes above it, stacked by layeredBrdfCosine's formula (composeLayers()).
// sheenAlbedo: E_sheen(NdotV) (raw); coatAlbedo: E_coat(NcdotV). layersLit = false: the layered
// lobes left dark, as before they saw the split sun (what the tests compare against).
inline glm::dvec3 sunLayeredBrdfCosine(const brdf::LayeredSurface& s, double sheenAlbedo, double coatAlbedo,
                                       const glm::dvec3& N, const glm::dvec3& Nc, const glm::dvec3& V,
                                       const glm::dvec3& L, double angularRadius, bool layersLit = true)
{
    glm::dvec3 out = sunBaseBrdfCosine(s, N, V, L, angularRadius) * sunLayersTransmittance(s, sheenAlbedo, coatAlbedo);
    if (!layersLit)
        return out;
    if (std::max({s.sheenColor.r, s.sheenColor.g, s.sheenColor.b}) > 0.0) {
        const glm::dvec3 sheen =
            s.sheenColor * (sunSheenBrdfCosine(s.sheenRoughness, N, V, L) * brdf::sheenNormalisation(sheenAlbedo));
        out += sheen * (s.clearcoat > 0.0 ? 1.0 - s.clearcoat * coatAlbedo : 1.0);
    }
    if (s.clearcoat > 0.0)
        out += glm::dvec3(s.clearcoat * sunClearcoatBrdfCosine(s.clearcoatRoughness, Nc, V, L, angularRadius));
    return out;
}

// The exact stack under the disc: layeredBrdfCosine averaged over it.
inline glm::dvec3 sunLayeredBrdfCosineReference(const brdf::LayeredSurface& s, double sheenAlbedo, double coatAlbedo,
                                                const glm::dvec3& N, const glm::dvec3& Nc, const glm::dvec3& V,
                                                const glm::dvec3& L, double angularRadius, int n)
{
    return averageOverSunDisc(L, angularRadius, n, [&](const glm::dvec3& l) {
        return brdf::layeredBrdfCosine(s, sheenAlbedo, coatAlbedo, N, Nc, V, l);
    });
}

} // namespace lookbench::sun
