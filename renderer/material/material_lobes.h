#pragma once
// When a layered lobe of the material matters: the one test the shader permutation (its
// MATERIAL_* bit), the Material panel's sections (collapsed when off) and the bench agree on. A
// lobe at glTF's default contributes exactly nothing, so its bit stays off and it costs nothing.

#include "material/material.h"

#include <algorithm>

namespace lookbench {

// clearcoatFactor > 0 (glTF multiplies any coat texture by the factor, so 0 is no coat at all).
inline bool clearcoatOn(const Material& m) { return m.clearcoat > 0.0f; }
// A sheen colour that is not black (glTF: sheenColorFactor 0 = no sheen).
inline bool sheenOn(const Material& m) { return std::max({m.sheenColor.r, m.sheenColor.g, m.sheenColor.b}) > 0.0f; }
// specularFactor or specularColorFactor away from 1 changes the dielectric's Fresnel, and so can a
// specular or specular colour texture (glTF multiplies it into the factor of 1).
inline bool specularOn(const Material& m)
{
    return m.specular != 1.0f || m.specularColor != glm::vec3(1.0f) || !m.texture(TextureSlot::Specular).empty() ||
           !m.texture(TextureSlot::SpecularColor).empty();
}
// KHR_materials_volume: a thickness under some transmission (thickness 0 is glTF's thin-walled surface,
// and the thickness texture multiplies the factor, so a factor of 0 is no volume at all).
inline bool volumeOn(const Material& m) { return m.transmission > 0.0f && m.thickness > 0.0f; }
// Alpha that matters: mask or blend (opaque ignores the alpha, as glTF's OPAQUE does).
inline bool alphaOn(const Material& m) { return m.alphaMode != AlphaMode::Opaque; }
// anisotropyStrength > 0 (the texture's blue channel multiplies it, so 0 is isotropic whatever the map).
inline bool anisotropyOn(const Material& m) { return m.anisotropy > 0.0f; }
// iridescenceFactor > 0 (its texture multiplies the factor, so 0 is no film whatever the maps).
inline bool iridescenceOn(const Material& m) { return m.iridescence > 0.0f; }

} // namespace lookbench
