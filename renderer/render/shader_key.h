#pragma once
// The permutation of the PBR program for one draw (Filament's "variant" idea): a small bit set of
// features, normalised so bits a permutation cannot use are dropped (parallax shadows without a height
// map or a light, vertex tangents without a map that needs a tangent frame). One cached program per
// distinct key; material sliders are uniforms and never change the key.

#include "gl/shader_library.h"

#include <cstdint>
#include <string>

namespace lookbench {

enum class ShaderFeature : std::uint32_t {
    HasBaseColorMap = 1u << 0,
    HasOrmMap = 1u << 1,
    HasNormalMap = 1u << 2,
    HasHeightMap = 1u << 3,
    HasEmissiveMap = 1u << 4,
    HasVertexTangents = 1u << 5,   // the mesh carries tangents; otherwise the frame comes from derivatives
    UsePunctualLight = 1u << 6,
    UseIbl = 1u << 7,
    UseMultiScatter = 1u << 8,
    MaterialTransmission = 1u << 9,
    ParallaxShadows = 1u << 10,
    AlphaMask = 1u << 11,          // glTF alphaMode MASK: discard below the cutoff
    AlphaBlend = 1u << 12,         // glTF alphaMode BLEND: premultiplied output, sorted back to front
    DoubleSided = 1u << 13,        // flip the normal on back faces
    HasOcclusionMap = 1u << 14,    // occlusion from its own texture (glTF), not from the ORM map's R
    HasTextureTransforms = 1u << 15, // per-slot UV matrix and UV set (glTF KHR_texture_transform, texCoord)
    HasUv1 = 1u << 16,             // some slot reads TEXCOORD_1 (needs HasTextureTransforms)
    // Layered lobes (docs/lobe-*.md), each set only when the material's factor makes it matter.
    MaterialClearcoat = 1u << 17,  // clearcoat > 0: a GGX coat over the base (KHR_materials_clearcoat)
    MaterialSheen = 1u << 18,      // sheen colour not black: Charlie sheen (KHR_materials_sheen)
    MaterialSpecular = 1u << 19,   // specular or its colour not 1: dielectric F0/F90 (KHR_materials_specular)
    MaterialAnisotropy = 1u << 20, // anisotropy > 0: stretched GGX and bent IBL reflection (KHR_materials_anisotropy)
    MaterialVolume = 1u << 21,     // transmission through a thickness: refraction and Beer-Lambert (KHR_materials_volume)
    HasClearcoatNormalMap = 1u << 22, // the coat's own normal map (needs MaterialClearcoat)
    HeightAsBump = 1u << 23,       // a height map without a normal map: normal from its gradient (pbr/bump.glsl)
    UsePointShadows = 1u << 24,    // the first point light's shadow map (render/shadow_pass.h; needs UsePunctualLight)
    UseContactOcclusion = 1u << 25, // the preview sphere occludes the sky of the rest (math/sphere_occlusion.h; needs UseIbl)
    // The HDRI's sun split off as a directional light of angular size (docs/hdri-sun.md): set only for
    // real-time frames of maps baked with BakeSettings::splitSun that found a sun.
    UseSunLight = 1u << 27,        // shaders/pbr/sun_light.glsl (needs UseIbl)
    UseSunShadows = 1u << 28,      // its directional shadow map (render/sun_shadow_pass.h; needs UseSunLight)
    UseShadowCatcher = 1u << 26,   // the ground shows only its shadows over the background (math/shadow_catcher.h)
    UseModelOcclusion = 1u << 30,  // the model occludes the ground's sky (render/ground_occlusion.h; needs UseIbl)
    HasThicknessMap = 1u << 31,    // the volume's thickness map, G channel (needs MaterialVolume)
    MaterialIridescence = 1u << 29, // iridescence > 0: thin-film Fresnel over the base (KHR_materials_iridescence)
};
// Bits the features occupy (render/program_variant.h gives them the low 32 bits of a program's key).
constexpr int kShaderFeatureBits = 32;

class ShaderKey {
public:
    ShaderKey() = default;
    static ShaderKey fromBits(std::uint32_t bits)
    {
        ShaderKey k;
        k.m_bits = bits;
        return k;
    }
    void set(ShaderFeature f, bool on = true)
    {
        if (on)
            m_bits |= std::uint32_t(f);
        else
            m_bits &= ~std::uint32_t(f);
    }
    bool has(ShaderFeature f) const { return (m_bits & std::uint32_t(f)) != 0; }
    std::uint32_t bits() const { return m_bits; }

    // Drops bits that the rest of the key makes meaningless, so equal programs get equal keys.
    ShaderKey normalised() const;
    // "#define" set of the normalised key (HAS_NORMAL_MAP=1 ...); absent features define nothing.
    ShaderDefines defines() const;
    // Readable form for the UI and the tests, e.g. "HAS_NORMAL_MAP|USE_IBL|USE_MULTISCATTER".
    std::string toString() const;

    bool operator==(const ShaderKey&) const = default;

private:
    std::uint32_t m_bits = 0;
};

// The define name of one feature (HAS_BASE_COLOR_MAP, USE_PUNCTUAL_LIGHT, ...).
const char* shaderFeatureDefine(ShaderFeature f);

} // namespace lookbench
