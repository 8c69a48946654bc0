#pragma once
// KHR_materials_volume on the CPU: the reference the GPU's MATERIAL_VOLUME path (shaders/pbr/volume.glsl,
// same function names) is tested against (docs/lobe-volume.md). Light refracted into a transmissive
// surface crosses `thickness` of the medium before it leaves; Beer-Lambert absorption along that path
// turns white into `attenuationColor` at `attenuationDistance`:
//     T = attenuationColor ^ (path / attenuationDistance) = exp(-sigma path), sigma = -ln(c) / d.
// The path and the environment direction follow the Khronos Sample Viewer: refract the view ray with
// 1 / ior, travel the thickness (scaled by the mesh's transform) along it, and look the environment
// up toward that exit point from the eye (an environment at infinity seen through the object).

#include <glm/glm.hpp>

namespace lookbench::volume {

// Attenuation colours are clamped up to this, so a black channel absorbs strongly but finitely
// (T = 1e-6 at one attenuation distance) and sigma * 0 is never inf * 0.
constexpr double kMinAttenuationColour = 1e-6;

// sigma per channel, per mesh unit: -ln(max(c, kMin)) / d; 0 (no absorption) for an infinite or
// non-positive distance, and for a channel of 1 or more (a medium never adds light).
glm::dvec3 absorptionCoefficient(const glm::dvec3& attenuationColor, double attenuationDistance);

// Beer-Lambert transmittance exp(-sigma * pathLength), in [0, 1] per channel.
glm::dvec3 volumeTransmittance(const glm::dvec3& absorption, double pathLength);

// The Sample Viewer's roughness of the transmitted lobe: the surface's, scaled by clamp(2 ior - 2, 0, 1)
// (an IOR near 1 barely bends light, so barely blurs it).
double transmissionRoughness(double perceptualRoughness, double ior);

struct VolumeLookup {
    glm::dvec3 direction{0.0, 0.0, -1.0}; // world direction the transmitted environment is looked up in
    glm::dvec3 transmittance{1.0};        // Beer-Lambert along the path
    double pathLength = 0.0;              // world units travelled inside
};

// At world position `position` with unit normal N, unit view vector V (toward the eye at `eye`):
// the refracted ray refract(-V, N, 1 / ior), `thickness` mesh units long, scaled per axis by
// `modelScale` (the lengths of the model matrix's columns), as the Sample Viewer does.
VolumeLookup volumeTransmissionLookup(const glm::dvec3& position, const glm::dvec3& N, const glm::dvec3& V,
                                      const glm::dvec3& eye, double ior, double thickness, const glm::dvec3& modelScale,
                                      const glm::dvec3& absorption);

// What the environment radiance along the lookup is multiplied by for the transmitted lobe, before
// the transmission weight and the dielectric's (1 - F) share: base colour (the surface's tint) times
// the volume's transmittance.
glm::dvec3 transmittedRadianceFactor(const glm::dvec3& baseColor, const VolumeLookup& lookup);

} // namespace lookbench::volume
