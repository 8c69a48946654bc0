#pragma once
// std140 mirrors of the UBOs in shaders/scene/frame_uniforms.glsl and
// shaders/pbr/material_uniforms.glsl. Only vec4 and mat4 members, so the C++ layout equals std140.

#include "material/material.h"

#include <glm/glm.hpp>

#include <array>
#include <cstddef>

namespace lookbench::render {

constexpr unsigned kFrameUniformBinding = 0;
constexpr unsigned kObjectUniformBinding = 1;
constexpr unsigned kMaterialUniformBinding = 2;

// Texture units, fixed by layout(binding = N) in the shaders: no uniform is ever looked up by name.
// Every unit the PBR program reads is listed here, once (renderer_test_shader_library checks that no
// two active samplers share one).
enum TextureUnit : unsigned {
    kUnitBaseColor = 0,
    kUnitOrm = 1,
    kUnitNormal = 2,
    kUnitHeight = 3,
    kUnitEmissive = 4,
    kUnitIrradiance = 5,
    kUnitPrefiltered = 6,
    kUnitBrdfLut = 7,
    kUnitEnvironment = 8,
    kUnitOcclusion = 9, // glTF occlusion in its own image or UVs (HAS_OCCLUSION_MAP)
    kUnitClearcoatNormal = 10, // TextureSlot::ClearcoatNormal (HAS_CLEARCOAT_NORMAL_MAP)
    kUnitShadowCompare = 11,   // the point light's shadow map, compare sampler (render/shadow_pass.h)
    kUnitShadowDepth = 12,     // the same map, raw depth for the PCSS blocker search
    kUnitSheenLut = 13,        // the sheen albedo table (ibl/sheen_lut.h), read under MATERIAL_SHEEN
    kUnitEnvironmentDensity = 14, // the reference mode's environment sampling density (REFERENCE_IBL)
    kUnitGroundOcclusion = 15,    // the model's ground occlusion map (render/ground_occlusion_texture.h)
    kUnitThickness = 16,          // TextureSlot::Thickness, G channel (HAS_THICKNESS_MAP)
    // The lobes' factor textures, read under their lobe's bit; an empty one is bound to 1x1 white.
    kUnitClearcoat = 18,
    kUnitClearcoatRoughness = 19,
    kUnitSheenColor = 20,
    kUnitSheenRoughness = 21,
    kUnitSpecular = 22,
    kUnitSpecularColor = 23,
    kUnitAnisotropy = 17,       // TextureSlot::Anisotropy (MATERIAL_ANISOTROPY, with MaterialUniforms::anisotropy.w)
    kUnitSunShadowCompare = 25, // the split-off sun's shadow map, compare sampler (render/sun_shadow_pass.h)
    kUnitSunShadowDepth = 26,   // the same map, raw depth for its PCSS blocker search
    kUnitIridescence = 27,          // TextureSlot::Iridescence, R (MATERIAL_IRIDESCENCE; white when empty)
    kUnitIridescenceThickness = 28, // TextureSlot::IridescenceThickness, G
};

// The unit a material texture slot is bound to. Roughness, Metallic and Occlusion have none: they are
// packed into the ORM map on load (material/orm_packing.h), so their ids stay 0 and are never bound.
constexpr unsigned textureSlotUnit(size_t slot)
{
    switch (TextureSlot(slot)) {
    case TextureSlot::ClearcoatNormal: return kUnitClearcoatNormal;
    case TextureSlot::Thickness: return kUnitThickness;
    case TextureSlot::Anisotropy: return kUnitAnisotropy;
    case TextureSlot::Clearcoat: return kUnitClearcoat;
    case TextureSlot::ClearcoatRoughness: return kUnitClearcoatRoughness;
    case TextureSlot::SheenColor: return kUnitSheenColor;
    case TextureSlot::SheenRoughness: return kUnitSheenRoughness;
    case TextureSlot::Specular: return kUnitSpecular;
    case TextureSlot::SpecularColor: return kUnitSpecularColor;
    case TextureSlot::Iridescence: return kUnitIridescence;
    case TextureSlot::IridescenceThickness: return kUnitIridescenceThickness;
    case TextureSlot::Roughness:
    case TextureSlot::Metallic:
    case TextureSlot::Occlusion: return kUnitOrm;
    default: return unsigned(kUnitBaseColor + slot); // BaseColor .. Emissive follow kUnitBaseColor
    }
}

// The lobe factor textures: sampled whenever their lobe's bit is on, so bound to white when empty.
constexpr bool isLobeFactorSlot(TextureSlot s)
{
    return s == TextureSlot::Clearcoat || s == TextureSlot::ClearcoatRoughness || s == TextureSlot::SheenColor ||
           s == TextureSlot::SheenRoughness || s == TextureSlot::Specular || s == TextureSlot::SpecularColor ||
           s == TextureSlot::Iridescence || s == TextureSlot::IridescenceThickness;
}

// Texture slots that carry their own UV set and KHR_texture_transform (MaterialUniforms::uvSlots);
// the GLSL twins are UV_* in shaders/pbr/material_info.glsl.
enum UvSlot : unsigned {
    kUvBaseColor = 0,
    kUvOrm = 1, // glTF metallicRoughness (and occlusion when it shares image and UVs)
    kUvNormal = 2,
    kUvEmissive = 3,
    kUvOcclusion = 4,
    kUvClearcoat = 5, // the lobes' textures on glTF models, each at its own texCoord and transform
    kUvClearcoatRoughness = 6,
    kUvSheenColor = 7,
    kUvSheenRoughness = 8,
    kUvSpecular = 9,
    kUvSpecularColor = 10,
    kUvClearcoatNormal = 11,
    kUvThickness = 12,  // the volume's thickness and the anisotropy's direction map on glTF models
    kUvAnisotropy = 13,
    kUvIridescence = 14, // the thin film's factor and thickness maps on glTF models
    kUvIridescenceThickness = 15,
    kUvSlotCount = 16,
};

// Every UvSlot's 2 x 3 UV matrix as the identity on UV set 0 (MaterialUniforms::uvSlots' layout).
inline std::array<glm::vec4, 2 * kUvSlotCount> identityUvSlots()
{
    std::array<glm::vec4, 2 * kUvSlotCount> rows{};
    for (unsigned slot = 0; slot < kUvSlotCount; ++slot) {
        rows[2 * slot] = glm::vec4(1.0f, 0.0f, 0.0f, 0.0f);
        rows[2 * slot + 1] = glm::vec4(0.0f, 1.0f, 0.0f, 0.0f);
    }
    return rows;
}

struct FrameUniforms {
    glm::mat4 view{1.0f};
    glm::mat4 projection{1.0f};
    glm::mat4 viewProjection{1.0f};
    glm::mat4 skyViewProjection{1.0f};
    glm::mat4 skyInverseViewProjection{1.0f};
    glm::mat4 environmentRotation{1.0f}; // about +Y only: shaders read its cos (m[0][0]) and sin (m[2][0])
    glm::vec4 cameraPosition{0.0f};
    glm::vec4 environment{0.0f}; // scale, max LOD, background LOD, background mode
    glm::vec4 backgroundColor{0.0f};
    glm::vec4 lightPosition{0.0f};
    glm::vec4 lightRadiance{0.0f};
    glm::vec4 extraLightPosition[3]{};  // SceneDescription::extraLights (kMaxExtraPointLights)
    glm::vec4 extraLightRadiance[3]{};
    glm::vec4 extraLightCount{0.0f};    // x: how many of the extra lights are enabled
    glm::vec4 display{1.0f, 1.0f, 0.0f, 0.0f}; // direct display only: exposure scale 2^EV, white point
    // The skybox's radiance scales, x for the environment (environment.x) and y for the solid
    // colour (1), both times display.x in a direct-display frame: the exposure folded in once.
    glm::vec4 sky{1.0f, 1.0f, 0.0f, 0.0f};
    // xy: this frame's first pixel in the whole image (a tile's offset, in render pixels, y up; 0
    // untiled), so per-pixel noise patterns stay put across tiles.
    glm::vec4 pixelOrigin{0.0f};
};

struct ObjectUniforms {
    glm::mat4 model{1.0f};
    glm::mat4 normalMatrix{1.0f};
    glm::vec4 color{0.0f};
};

struct MaterialUniforms {
    glm::vec4 baseColorFactor{1.0f};
    glm::vec4 surface{0.0f};     // metallic, roughness, AO strength, normal strength
    glm::vec4 parallax{0.0f};    // scale, min steps, max steps, green sign
    glm::vec4 emissive{0.0f};    // rgb emissive, alpha cutoff
    glm::vec4 optics{0.0f};      // IOR, transmission, specular occlusion, dielectric f0 ((IOR - 1) / (IOR + 1))^2
    glm::vec4 uvTransform{1.0f, 1.0f, 0.0f, 0.0f};
    // Per UvSlot s, the 2 x 3 affine UV matrix as two rows (read only under HAS_TEXTURE_TRANSFORMS):
    // uvSlots[2s] = (m00, m01, m02, UV set 0 or 1), uvSlots[2s + 1] = (m10, m11, m12, 0), so
    // u' = dot(row0.xyz, (u, v, 1)) and v' = dot(row1.xyz, (u, v, 1)). Identity by default.
    std::array<glm::vec4, 2 * kUvSlotCount> uvSlots = identityUvSlots();
    // Layered lobes (read only under their permutation bits, docs/lobe-*.md):
    // The roughness factors are glTF's [0, 1]: the shader multiplies its texture in, then clamps.
    glm::vec4 clearcoat{0.0f}; // x factor, y perceptual roughness factor, z coat normal strength
    glm::vec4 sheen{0.0f};     // rgb colour, a perceptual roughness factor
    // rgb: IOR's F0 x specularColorFactor (unclamped), a: specularFactor; the shader applies the
    // textures, then F0 = min(rgb x colour map, 1) x a x specular map, F90 = a x specular map.
    glm::vec4 specular{0.04f, 0.04f, 0.04f, 1.0f};
    // KHR_materials_volume (MATERIAL_VOLUME, math/volume_transmission.h): rgb the absorption coefficient
    // per mesh unit (0: none), a the thickness factor in mesh units.
    glm::vec4 volume{0.0f};
    glm::vec4 anisotropy{0.0f, 1.0f, 0.0f, 0.0f};  // strength, cos and sin of the rotation, 1 with a direction map
    // KHR_materials_iridescence (MATERIAL_IRIDESCENCE): factor, film IOR, thickness minimum and maximum (nm).
    glm::vec4 iridescence{0.0f, 1.3f, 100.0f, 400.0f};
};

static_assert(sizeof(FrameUniforms) == 6 * 64 + 6 * 16 + 9 * 16);
static_assert(sizeof(ObjectUniforms) == 2 * 64 + 16);
static_assert(sizeof(MaterialUniforms) == 6 * 16 + 2 * kUvSlotCount * 16 + 6 * 16);

} // namespace lookbench::render
