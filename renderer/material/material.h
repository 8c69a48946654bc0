#pragma once
// The material an artist edits: plain values, no GL. The JSON document (material_json.h) reads and
// writes exactly this; the renderer turns it into uniforms, textures and a shader permutation.

#include <glm/glm.hpp>

#include <array>
#include <limits>
#include <string>

namespace lookbench {

// ClearcoatNormal (schema 2): the coat's own tangent-space normal map (glTF clearcoatNormalTexture).
// Thickness (schema 2): the volume's thickness in its G channel (glTF KHR_materials_volume thicknessTexture).
// Clearcoat .. SpecularColor: the lobes' factor textures, glTF's meaning (each multiplies its factor).
// Roughness, Metallic, Occlusion: separate data maps, one channel each, packed into the ORM layout on
// load (material/orm_packing.h); the one named wins over the ORM map's channel.
// Anisotropy: glTF anisotropyTexture, RG = direction in tangent space ([0, 1] -> [-1, 1]), B = strength.
// Iridescence (R x the factor), IridescenceThickness (G: minimum..maximum): KHR_materials_iridescence's maps.
enum class TextureSlot {
    BaseColor, Orm, Normal, Height, Emissive, ClearcoatNormal, Thickness,
    Clearcoat, ClearcoatRoughness, SheenColor, SheenRoughness, Specular, SpecularColor,
    Roughness, Metallic, Occlusion, Anisotropy,
    Iridescence, IridescenceThickness,
    Count
};
constexpr size_t kTextureSlotCount = size_t(TextureSlot::Count);

// How a slot's pixels are interpreted. Colour maps default to sRGB, data maps to Raw (never converted).
enum class TextureColorSpace { Srgb, Linear, Raw, Ocio };

// The channel a single-channel slot reads (Roughness, Metallic, Occlusion); other slots ignore it.
enum class TextureChannel { R, G, B, A };

struct TextureRef {
    std::string path;                          // absolute, or relative to the material's JSON file
    TextureColorSpace colorSpace = TextureColorSpace::Raw;
    std::string ocioColorSpace;                // when colorSpace == Ocio: a colour space of the OCIO config
    TextureChannel channel = TextureChannel::R; // Roughness / Metallic / Occlusion: the channel read
    bool empty() const { return path.empty(); }
};

enum class NormalConvention { OpenGL, DirectX }; // DirectX flips green

// glTF's alphaMode: opaque ignores alpha, mask discards below the cutoff, blend composites back to front.
enum class AlphaMode { Opaque, Mask, Blend };

struct Material {
    std::string name = "Default";
    glm::vec3 baseColor{0.8f, 0.8f, 0.8f};      // linear, multiplies the base colour map
    float metallic = 0.0f;                      // [0, 1]
    float roughness = 0.5f;                     // perceptual, [0, 1]; alpha = roughness^2
    float aoStrength = 1.0f;                    // [0, 1], mixes the ORM red channel in
    float normalStrength = 1.0f;                // scales the tangent-space XY of the normal map
    float parallaxScale = 0.05f;                // UV units of depth at height 0
    int parallaxMinSteps = 8;
    int parallaxMaxSteps = 48;
    bool parallaxShadows = false;
    glm::vec3 emissiveColor{0.0f};              // linear
    float emissiveStrength = 1.0f;              // multiplies emissiveColor (KHR_materials_emissive_strength)
    float ior = 1.5f;                           // F0 = ((ior - 1) / (ior + 1))^2 for dielectrics
    float transmission = 0.0f;                  // [0, 1], refraction through the environment
    float specularOcclusion = 1.0f;
    // Layered lobes (schema 2; docs/lobe-*.md). Each takes glTF's default, where the lobe is off.
    float clearcoat = 0.0f;                     // [0, 1] KHR_materials_clearcoat clearcoatFactor
    float clearcoatRoughness = 0.0f;            // perceptual, [0, 1]
    glm::vec3 sheenColor{0.0f};                 // linear; black = no sheen (KHR_materials_sheen)
    float sheenRoughness = 0.0f;                // perceptual, [0, 1]
    float specular = 1.0f;                      // [0, 1] dielectric specular weight (KHR_materials_specular)
    glm::vec3 specularColor{1.0f};              // linear, tints the dielectric F0
    // Opacity (schema 2, docs/opacity.md): glTF's alphaMode, baseColorFactor's alpha and alphaCutoff.
    float opacity = 1.0f;                       // [0, 1], multiplies the base colour map's alpha
    AlphaMode alphaMode = AlphaMode::Opaque;
    float alphaCutoff = 0.5f;                   // AlphaMode::Mask: alpha below it is discarded
    // Volume under transmission (schema 2, KHR_materials_volume, docs/lobe-volume.md).
    float thickness = 0.0f;                     // mesh units; 0 = thin-walled (no volume)
    glm::vec3 attenuationColor{1.0f};           // linear, the colour white light becomes at attenuationDistance
    float attenuationDistance = std::numeric_limits<float>::infinity(); // mesh units; infinite = no absorption
    float anisotropy = 0.0f;                    // [0, 1] KHR_materials_anisotropy anisotropyStrength
    float anisotropyRotation = 0.0f;            // radians, counter-clockwise from the tangent
    // Thin film over the base (schema 2, KHR_materials_iridescence, docs/lobe-iridescence.md).
    float iridescence = 0.0f;                   // [0, 1] iridescenceFactor; 0 = no film
    float iridescenceIor = 1.3f;                // the film's IOR
    glm::vec2 iridescenceThickness{100.0f, 400.0f}; // nm, [minimum, maximum]; the maximum without a thickness map
    glm::vec2 uvTiling{1.0f, 1.0f};
    glm::vec2 uvOffset{0.0f, 0.0f};
    NormalConvention normalConvention = NormalConvention::OpenGL;
    std::array<TextureRef, kTextureSlotCount> textures{
        TextureRef{{}, TextureColorSpace::Srgb, {}}, TextureRef{}, TextureRef{}, TextureRef{},
        TextureRef{{}, TextureColorSpace::Srgb, {}}, TextureRef{}, TextureRef{},
        TextureRef{}, TextureRef{}, TextureRef{{}, TextureColorSpace::Srgb, {}}, TextureRef{}, TextureRef{},
        TextureRef{{}, TextureColorSpace::Srgb, {}},
        // Separate maps default to the channel the ORM layout gives them (a grey map reads the same).
        TextureRef{{}, TextureColorSpace::Raw, {}, TextureChannel::G},
        TextureRef{{}, TextureColorSpace::Raw, {}, TextureChannel::B},
        TextureRef{{}, TextureColorSpace::Raw, {}, TextureChannel::R}, TextureRef{},
        TextureRef{}, TextureRef{}};

    TextureRef& texture(TextureSlot s) { return textures[size_t(s)]; }
    const TextureRef& texture(TextureSlot s) const { return textures[size_t(s)]; }
    bool operator==(const Material&) const = default;
};

inline bool operator==(const TextureRef& a, const TextureRef& b)
{
    return a.path == b.path && a.colorSpace == b.colorSpace && a.ocioColorSpace == b.ocioColorSpace &&
           a.channel == b.channel;
}

} // namespace lookbench
