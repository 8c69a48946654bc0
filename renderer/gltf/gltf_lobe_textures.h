#pragma once
// Where the material's lobe texture slots live in glTF: a textureInfo inside the lobe's extension
// object (KHR_materials_clearcoat's clearcoatTexture, ...,
// KHR_materials_volume's thicknessTexture, KHR_materials_anisotropy's anisotropyTexture). One table for the material export, the
// material import and the model loader, so the three agree on names and colour spaces.

#include "material/material.h"

namespace lookbench {

struct GltfExtensionTexture {
    TextureSlot slot;
    const char* extension; // KHR_materials_*
    const char* key;       // the textureInfo's member name
    bool srgb;             // glTF's colour textures (sRGB); the rest are data
};

constexpr GltfExtensionTexture kGltfExtensionTextures[] = {
    {TextureSlot::ClearcoatNormal, "KHR_materials_clearcoat", "clearcoatNormalTexture", false},
    {TextureSlot::Clearcoat, "KHR_materials_clearcoat", "clearcoatTexture", false},
    {TextureSlot::ClearcoatRoughness, "KHR_materials_clearcoat", "clearcoatRoughnessTexture", false},
    {TextureSlot::SheenColor, "KHR_materials_sheen", "sheenColorTexture", true},
    {TextureSlot::SheenRoughness, "KHR_materials_sheen", "sheenRoughnessTexture", false},
    {TextureSlot::Specular, "KHR_materials_specular", "specularTexture", false},
    {TextureSlot::SpecularColor, "KHR_materials_specular", "specularColorTexture", true},
    {TextureSlot::Iridescence, "KHR_materials_iridescence", "iridescenceTexture", false},
    {TextureSlot::IridescenceThickness, "KHR_materials_iridescence", "iridescenceThicknessTexture", false},
    // Data maps of their lobe, not factor multipliers bound to white: G the thickness; RG the
    // direction in [-1, 1] tangent space and B a strength multiplier.
    {TextureSlot::Thickness, "KHR_materials_volume", "thicknessTexture", false},
    {TextureSlot::Anisotropy, "KHR_materials_anisotropy", "anisotropyTexture", false},
};

} // namespace lookbench
