#include "math/iridescent_lobe.h"

#include "math/brdf.h"
#include "math/constants.h"
#include "math/iridescence.h"

#include <algorithm>
#include <cmath>

namespace lookbench::brdf {

glm::dvec3 iridescenceFresnel(const glm::dvec3& f0, const glm::dvec3& f90, double filmIor, double thicknessNm,
                              double cosTheta)
{
    const glm::dvec3 weight = glm::max(f90, glm::dvec3(1e-4));
    return evalIridescence(1.0, filmIor, cosTheta, thicknessNm, glm::min(f0 / weight, glm::dvec3(1.0))) * f90;
}

double iridescenceWeight(double factor, double thicknessNm)
{
    return thicknessNm > 0.0 ? std::clamp(factor, 0.0, 1.0) : 0.0;
}

glm::dvec3 iridescentPunctualBrdfCosine(const IridescentSurface& s, const glm::dvec3& N, const glm::dvec3& V,
                                        const glm::dvec3& L)
{
    const double NdotL = glm::dot(N, L);
    if (NdotL <= 0.0)
        return glm::dvec3(0.0);
    const double NdotV = std::clamp(glm::dot(N, V), 1e-4, 1.0);
    const glm::dvec3 H = glm::normalize(L + V);
    const double NdotH = std::clamp(glm::dot(N, H), 0.0, 1.0);
    const double VdotH = std::clamp(glm::dot(V, H), 0.0, 1.0);
    const double alpha = s.perceptualRoughness * s.perceptualRoughness;
    const double D = distributionGgx(NdotH, alpha);
    const double G = geometrySmith(NdotV, NdotL, smithKDirect(s.perceptualRoughness));
    const double x5 = std::pow(1.0 - VdotH, 5.0);
    const glm::dvec3 schlick = s.f0 + (s.f90 - s.f0) * x5;
    const glm::dvec3 film = iridescenceFresnel(s.f0, s.f90, s.filmIor, s.thicknessNm, NdotV);
    const glm::dvec3 F = glm::mix(schlick, film, iridescenceWeight(s.factor, s.thicknessNm));
    const glm::dvec3 specular = D * G * F / (4.0 * NdotV * NdotL) * s.specularCompensation;
    const glm::dvec3 diffuse = (glm::dvec3(1.0) - F) * s.diffuseColor * kInvPi;
    return (specular + diffuse) * NdotL;
}

SplitSumWeights iridescentSplitSumWeights(const IridescentSurface& s, double NdotV, const glm::dvec2& lut,
                                          bool multiScatter)
{
    const double weight = iridescenceWeight(s.factor, s.thicknessNm);
    const glm::dvec3 film = iridescenceFresnel(s.f0, s.f90, s.filmIor, s.thicknessNm, NdotV);
    const glm::dvec3 mixedF0 = glm::mix(s.f0, glm::clamp(schlickToF0(film, s.f90, NdotV), 0.0, 1.0), weight);
    const glm::dvec3 fssEss = mixedF0 * lut.x + s.f90 * lut.y;
    SplitSumWeights w;
    w.specular = fssEss;
    if (!multiScatter) {
        w.dielectric = glm::dvec3(1.0) - fssEss;
        return w;
    }
    const double ess = lut.x + lut.y, ems = 1.0 - ess;
    const glm::dvec3 favg = mixedF0 + (s.f90 - mixedF0) / 21.0;
    w.multiScatter = ems * fssEss * favg / (glm::dvec3(1.0) - favg * ems);
    w.dielectric = glm::dvec3(1.0) - fssEss - w.multiScatter;
    return w;
}

} // namespace lookbench::brdf
