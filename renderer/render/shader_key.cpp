#include "render/shader_key.h"


namespace lookbench {
namespace {
constexpr ShaderFeature kAllFeatures[] = {
    ShaderFeature::HasBaseColorMap,  ShaderFeature::HasOrmMap,        ShaderFeature::HasNormalMap,
    ShaderFeature::HasHeightMap,     ShaderFeature::HasEmissiveMap,   ShaderFeature::HasVertexTangents,
    ShaderFeature::UsePunctualLight, ShaderFeature::UseIbl,           ShaderFeature::UseMultiScatter,
    ShaderFeature::MaterialTransmission, ShaderFeature::ParallaxShadows, ShaderFeature::AlphaMask,
    ShaderFeature::AlphaBlend,       ShaderFeature::DoubleSided,      ShaderFeature::HasOcclusionMap,
    ShaderFeature::HasTextureTransforms, ShaderFeature::HasUv1,
    ShaderFeature::HeightAsBump, ShaderFeature::UsePointShadows, ShaderFeature::UseContactOcclusion,
    ShaderFeature::MaterialClearcoat, ShaderFeature::MaterialSheen, ShaderFeature::MaterialSpecular,
    ShaderFeature::HasClearcoatNormalMap,
    ShaderFeature::UseShadowCatcher, ShaderFeature::UseModelOcclusion,
    ShaderFeature::MaterialVolume, ShaderFeature::HasThicknessMap,
    ShaderFeature::UseSunLight, ShaderFeature::UseSunShadows,
    ShaderFeature::MaterialAnisotropy,
    ShaderFeature::MaterialIridescence,
};
} // namespace

const char* shaderFeatureDefine(ShaderFeature f)
{
    switch (f) {
    case ShaderFeature::HasBaseColorMap: return "HAS_BASE_COLOR_MAP";
    case ShaderFeature::HasOrmMap: return "HAS_ORM_MAP";
    case ShaderFeature::HasNormalMap: return "HAS_NORMAL_MAP";
    case ShaderFeature::HasHeightMap: return "HAS_HEIGHT_MAP";
    case ShaderFeature::HasEmissiveMap: return "HAS_EMISSIVE_MAP";
    case ShaderFeature::HasVertexTangents: return "HAS_VERTEX_TANGENTS";
    case ShaderFeature::UsePunctualLight: return "USE_PUNCTUAL_LIGHT";
    case ShaderFeature::UseIbl: return "USE_IBL";
    case ShaderFeature::UseMultiScatter: return "USE_MULTISCATTER";
    case ShaderFeature::MaterialTransmission: return "MATERIAL_TRANSMISSION";
    case ShaderFeature::ParallaxShadows: return "PARALLAX_SHADOWS";
    case ShaderFeature::AlphaMask: return "ALPHA_MASK";
    case ShaderFeature::AlphaBlend: return "ALPHA_BLEND";
    case ShaderFeature::DoubleSided: return "DOUBLE_SIDED";
    case ShaderFeature::HasOcclusionMap: return "HAS_OCCLUSION_MAP";
    case ShaderFeature::HasTextureTransforms: return "HAS_TEXTURE_TRANSFORMS";
    case ShaderFeature::HasUv1: return "HAS_UV1";
    case ShaderFeature::HeightAsBump: return "HEIGHT_AS_BUMP";
    case ShaderFeature::UsePointShadows: return "USE_POINT_SHADOWS";
    case ShaderFeature::UseContactOcclusion: return "USE_CONTACT_OCCLUSION";
    case ShaderFeature::MaterialClearcoat: return "MATERIAL_CLEARCOAT";
    case ShaderFeature::MaterialSheen: return "MATERIAL_SHEEN";
    case ShaderFeature::MaterialSpecular: return "MATERIAL_SPECULAR";
    case ShaderFeature::HasClearcoatNormalMap: return "HAS_CLEARCOAT_NORMAL_MAP";
    case ShaderFeature::UseShadowCatcher: return "USE_SHADOW_CATCHER";
    case ShaderFeature::UseModelOcclusion: return "USE_MODEL_OCCLUSION";
    case ShaderFeature::MaterialVolume: return "MATERIAL_VOLUME";
    case ShaderFeature::HasThicknessMap: return "HAS_THICKNESS_MAP";
    case ShaderFeature::UseSunLight: return "USE_SUN_LIGHT";
    case ShaderFeature::UseSunShadows: return "USE_SUN_SHADOWS";
    case ShaderFeature::MaterialAnisotropy: return "MATERIAL_ANISOTROPY";
    case ShaderFeature::MaterialIridescence: return "MATERIAL_IRIDESCENCE";
    }
    return "UNKNOWN_FEATURE";
}

ShaderKey ShaderKey::normalised() const
{
    // Bits no feature is named for (20 is kept for anisotropy) define nothing:
    // dropped, so they never make a second key for one program.
    std::uint32_t known = 0;
    for (ShaderFeature f : kAllFeatures)
        known |= std::uint32_t(f);
    ShaderKey k = ShaderKey::fromBits(m_bits & known);
    // The coat's normal map means nothing without a coat.
    if (!has(ShaderFeature::MaterialClearcoat))
        k.set(ShaderFeature::HasClearcoatNormalMap, false);
    const bool needsFrame = has(ShaderFeature::HasNormalMap) || has(ShaderFeature::HasHeightMap) ||
                            k.has(ShaderFeature::HasClearcoatNormalMap) || has(ShaderFeature::MaterialAnisotropy);
    if (!needsFrame)
        k.set(ShaderFeature::HasVertexTangents, false);
    // Self-shadowing marches toward the point light through the height field: needs both.
    if (!has(ShaderFeature::HasHeightMap) || !has(ShaderFeature::UsePunctualLight))
        k.set(ShaderFeature::ParallaxShadows, false);
    // Refraction samples the environment; without one there is nothing to see through.
    if (!has(ShaderFeature::UseIbl))
        k.set(ShaderFeature::MaterialTransmission, false);
    if (has(ShaderFeature::AlphaBlend))
        k.set(ShaderFeature::AlphaMask, false);
    // A volume is what transmitted light crosses: nothing without transmission; its map nothing without it.
    if (!k.has(ShaderFeature::MaterialTransmission))
        k.set(ShaderFeature::MaterialVolume, false);
    if (!k.has(ShaderFeature::MaterialVolume))
        k.set(ShaderFeature::HasThicknessMap, false);
    // Bump from the height map only where there is one and no normal map says otherwise.
    if (!has(ShaderFeature::HasHeightMap) || has(ShaderFeature::HasNormalMap))
        k.set(ShaderFeature::HeightAsBump, false);
    // The second UV set is only read through the per-slot transforms.
    if (!has(ShaderFeature::HasTextureTransforms))
        k.set(ShaderFeature::HasUv1, false);
    // The shadow map is the point light's.
    if (!has(ShaderFeature::UsePunctualLight))
        k.set(ShaderFeature::UsePointShadows, false);
    // The sphere occludes the environment; without one there is nothing to occlude.
    if (!has(ShaderFeature::UseIbl))
        k.set(ShaderFeature::UseContactOcclusion, false);
    if (!has(ShaderFeature::UseIbl))
        k.set(ShaderFeature::UseModelOcclusion, false);
    // The sun is a part of the environment (split off it), and its shadow map is the sun's.
    if (!has(ShaderFeature::UseIbl))
        k.set(ShaderFeature::UseSunLight, false);
    if (!k.has(ShaderFeature::UseSunLight))
        k.set(ShaderFeature::UseSunShadows, false);
    return k;
}

ShaderDefines ShaderKey::defines() const
{
    ShaderDefines d;
    const ShaderKey k = normalised();
    for (ShaderFeature f : kAllFeatures)
        if (k.has(f))
            d.emplace(shaderFeatureDefine(f), "1");
    return d;
}

std::string ShaderKey::toString() const
{
    std::string s;
    const ShaderKey k = normalised();
    for (ShaderFeature f : kAllFeatures) {
        if (!k.has(f))
            continue;
        if (!s.empty())
            s += '|';
        s += shaderFeatureDefine(f);
    }
    return s;
}

} // namespace lookbench
