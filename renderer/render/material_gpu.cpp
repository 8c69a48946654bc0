#include "render/material_gpu.h"

#include "material/material_lobes.h"
#include "math/constants.h"
#include "math/layered_brdf.h"
#include "math/volume_transmission.h"
#include "material/orm_packing.h"
#include "material/texture_channels.h"

#include <algorithm>
#include <cmath>

namespace lookbench::render {

MaterialUniforms materialUniforms(const Material& m)
{
    MaterialUniforms u;
    u.baseColorFactor = glm::vec4(m.baseColor, std::clamp(m.opacity, 0.0f, 1.0f));
    u.surface = glm::vec4(m.metallic, m.roughness, m.aoStrength, m.normalStrength);
    const float minSteps = float(std::max(m.parallaxMinSteps, 1));
    u.parallax = glm::vec4(m.parallaxScale, minSteps, float(std::max(m.parallaxMaxSteps, int(minSteps))),
                           m.normalConvention == NormalConvention::DirectX ? -1.0f : 1.0f);
    u.emissive = glm::vec4(m.emissiveColor * m.emissiveStrength, m.alphaCutoff);
    // w: the dielectric's normal-incidence reflectance ((n - 1) / (n + 1))^2, once per material
    // rather than a division on every pixel.
    const float n = std::max(m.ior, 1.0f), r0 = (n - 1.0f) / (n + 1.0f);
    u.optics = glm::vec4(m.ior, m.transmission, m.specularOcclusion, r0 * r0);
    u.uvTransform = glm::vec4(m.uvTiling, m.uvOffset);
    // Factors only: the shader multiplies the lobes' textures in and clamps afterwards (glTF's order),
    // to kMinShadingRoughness and kMinSheenRoughness (shaders/pbr/layers.glsl).
    u.clearcoat = glm::vec4(std::clamp(m.clearcoat, 0.0f, 1.0f), std::clamp(m.clearcoatRoughness, 0.0f, 1.0f),
                            m.normalStrength, 0.0f);
    u.sheen = glm::vec4(m.sheenColor, std::clamp(m.sheenRoughness, 0.0f, 1.0f));
    // KHR_materials_specular: the IOR's F0 tinted by the colour factor, unclamped, and the weight; the
    // shader finishes brdf::dielectricSpecular() with the textures (material_info.glsl).
    u.specular = glm::vec4(r0 * r0 * m.specularColor, std::clamp(m.specular, 0.0f, 1.0f));
    const glm::dvec3 absorption = volume::absorptionCoefficient(glm::dvec3(m.attenuationColor), m.attenuationDistance);
    u.volume = glm::vec4(glm::vec3(absorption), std::max(m.thickness, 0.0f));
    u.anisotropy = glm::vec4(std::clamp(m.anisotropy, 0.0f, 1.0f), std::cos(m.anisotropyRotation),
                             std::sin(m.anisotropyRotation), m.texture(TextureSlot::Anisotropy).empty() ? 0.0f : 1.0f);
    // The thickness range as given (a minimum above the maximum is glTF's too: G runs from one to the other).
    u.iridescence = glm::vec4(std::clamp(m.iridescence, 0.0f, 1.0f), std::max(m.iridescenceIor, 1.0f),
                              std::max(m.iridescenceThickness.x, 0.0f), std::max(m.iridescenceThickness.y, 0.0f));
    return u;
}

MaterialUniforms materialUniforms(const Material& m, const MaterialTextures& t)
{
    MaterialUniforms u = materialUniforms(m);
    u.anisotropy.w = t[TextureSlot::Anisotropy] != 0 ? 1.0f : 0.0f;
    return u;
}

MaterialTextures resolveMaterialTextures(const Material& m, TextureCache& cache)
{
    MaterialTextures t;
    for (size_t i = 0; i < kTextureSlotCount; ++i)
        if (!isOrmChannelSlot(TextureSlot(i)) && TextureSlot(i) != TextureSlot::Orm)
            t.ids[i] = cache.get(m.textures[i]);
    // Separate roughness / metallic / occlusion maps are packed with the ORM map into one ORM texture.
    t.ids[size_t(TextureSlot::Orm)] = cache.getOrm(ormInputs(m));
    t.white = cache.white();
    return t;
}

ShaderKey materialKey(ShaderKey k, const Material& m, const MaterialTextures& t)
{
    k.set(ShaderFeature::HasBaseColorMap, t[TextureSlot::BaseColor] != 0);
    k.set(ShaderFeature::HasOrmMap, t[TextureSlot::Orm] != 0);
    k.set(ShaderFeature::HasNormalMap, t[TextureSlot::Normal] != 0);
    k.set(ShaderFeature::HasHeightMap, t[TextureSlot::Height] != 0);
    k.set(ShaderFeature::HeightAsBump, t[TextureSlot::Height] != 0 && t[TextureSlot::Normal] == 0);
    k.set(ShaderFeature::HasEmissiveMap, t[TextureSlot::Emissive] != 0);
    k.set(ShaderFeature::HasOcclusionMap, t.occlusion != 0);
    k.set(ShaderFeature::HasTextureTransforms, t.perSlotUvs);
    k.set(ShaderFeature::HasUv1, t.perSlotUvs && t.uv1);
    k.set(ShaderFeature::MaterialTransmission, m.transmission > 0.0f);
    k.set(ShaderFeature::ParallaxShadows, m.parallaxShadows);
    k.set(ShaderFeature::MaterialClearcoat, clearcoatOn(m));
    k.set(ShaderFeature::MaterialSheen, sheenOn(m));
    // A specular texture can lower F0 even at factor 1 (glTF multiplies), so it turns the lobe on.
    k.set(ShaderFeature::MaterialSpecular,
          specularOn(m) || t[TextureSlot::Specular] != 0 || t[TextureSlot::SpecularColor] != 0);
    k.set(ShaderFeature::HasClearcoatNormalMap, t[TextureSlot::ClearcoatNormal] != 0);
    k.set(ShaderFeature::AlphaMask, m.alphaMode == AlphaMode::Mask);
    k.set(ShaderFeature::AlphaBlend, m.alphaMode == AlphaMode::Blend);
    k.set(ShaderFeature::MaterialVolume, volumeOn(m));
    k.set(ShaderFeature::HasThicknessMap, volumeOn(m) && t[TextureSlot::Thickness] != 0);
    k.set(ShaderFeature::MaterialAnisotropy, anisotropyOn(m));
    k.set(ShaderFeature::MaterialIridescence, iridescenceOn(m));
    return k;
}

void bindMaterialTextures(const MaterialTextures& t)
{
    for (size_t i = 0; i < kTextureSlotCount; ++i) {
        // A lobe's empty slot reads white (the factor alone): its unit may hold another draw's map.
        const GLuint id = t.ids[i] ? t.ids[i] : isLobeFactorSlot(TextureSlot(i)) ? t.white : 0;
        if (id)
            glBindTextureUnit(GLuint(textureSlotUnit(i)), id);
    }
    if (t.occlusion)
        glBindTextureUnit(kUnitOcclusion, t.occlusion);
}

} // namespace lookbench::render
