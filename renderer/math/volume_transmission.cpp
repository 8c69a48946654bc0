#include "math/volume_transmission.h"

#include <algorithm>
#include <cmath>

namespace lookbench::volume {

glm::dvec3 absorptionCoefficient(const glm::dvec3& attenuationColor, double attenuationDistance)
{
    if (!(attenuationDistance > 0.0) || !std::isfinite(attenuationDistance))
        return glm::dvec3(0.0);
    glm::dvec3 sigma;
    for (int c = 0; c < 3; ++c) {
        const double colour = std::isfinite(attenuationColor[c]) ? attenuationColor[c] : 1.0;
        sigma[c] = -std::log(std::clamp(colour, kMinAttenuationColour, 1.0)) / attenuationDistance;
    }
    return sigma;
}

glm::dvec3 volumeTransmittance(const glm::dvec3& absorption, double pathLength)
{
    return glm::exp(-absorption * std::max(pathLength, 0.0));
}

double transmissionRoughness(double perceptualRoughness, double ior)
{
    return perceptualRoughness * std::clamp(ior * 2.0 - 2.0, 0.0, 1.0);
}

VolumeLookup volumeTransmissionLookup(const glm::dvec3& position, const glm::dvec3& N, const glm::dvec3& V,
                                      const glm::dvec3& eye, double ior, double thickness, const glm::dvec3& modelScale,
                                      const glm::dvec3& absorption)
{
    VolumeLookup out;
    const glm::dvec3 refracted = glm::refract(-V, N, 1.0 / std::max(ior, 1.0));
    // Entering from outside (IOR >= 1) never reflects totally; a zero vector only for a degenerate N.
    const double length = glm::length(refracted);
    const glm::dvec3 ray = length > 0.0 ? refracted / length * std::max(thickness, 0.0) * modelScale : glm::dvec3(0.0);
    const glm::dvec3 toExit = position + ray - eye;
    const double exitDistance = glm::length(toExit);
    out.direction = exitDistance > 0.0 ? toExit / exitDistance : -V;
    out.pathLength = glm::length(ray);
    out.transmittance = volumeTransmittance(absorption, out.pathLength);
    return out;
}

glm::dvec3 transmittedRadianceFactor(const glm::dvec3& baseColor, const VolumeLookup& lookup)
{
    return baseColor * lookup.transmittance;
}

} // namespace lookbench::volume
