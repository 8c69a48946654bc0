#include "render/material_gpu.h"

#include "material/material_lobes.h"
#include "math/constants.h"
#include "math/layered_brdf.h"

#include <algorithm>
#include <cmath>

namespace lookbench::render {

MaterialUniforms materialUniforms(const Material& m)
{
    MaterialUniforms u;
    u.baseColorFactor = glm::vec4(m.baseColor, 1.0f);
    u.surface = glm::vec4(m.metallic, m.roughness, m.aoStrength, m.normalStrength);
    const float minSteps = float(std::max(m.parallaxMinSteps, 1));
    u.parallax = glm::vec4(m.parallaxScale, minSteps, float(std::max(m.parallaxMaxSteps, int(minSteps))),
                           m.normalConvention == NormalConvention::DirectX ? -1.0f : 1.0f);
    u.emissive = glm::vec4(m.emissiveColor * m.emissiveStrength, 0.5f);
    // w: the dielectric's normal-incidence reflectance ((n - 1) / (n + 1))^2, once per material
    // rather than a division on every pixel.
    const float n = std::max(m.ior, 1.0f), r0 = (n - 1.0f) / (n + 1.0f);
    u.optics = glm::vec4(m.ior, m.transmission, m.specularOcclusion, r0 * r0);
    u.uvTransform = glm::vec4(m.uvTiling, m.uvOffset);
    u.clearcoat = glm::vec4(std::clamp(m.clearcoat, 0.0f, 1.0f),
                            std::clamp(m.clearcoatRoughness, kMinShadingRoughness, 1.0f), m.normalStrength, 0.0f);
    u.sheen = glm::vec4(m.sheenColor, std::clamp(m.sheenRoughness, float(brdf::kMinSheenRoughness), 1.0f));
    // KHR_materials_specular: the dielectric's F0 tinted and both F0 and F90 weighted, once per material.
    const brdf::DielectricSpecular d =
        brdf::dielectricSpecular(m.ior, std::clamp(m.specular, 0.0f, 1.0f), glm::dvec3(m.specularColor));
    u.specular = glm::vec4(glm::vec3(d.f0), float(d.f90));
    u.anisotropy = glm::vec4(std::clamp(m.anisotropy, 0.0f, 1.0f), std::cos(m.anisotropyRotation),
                             std::sin(m.anisotropyRotation), m.texture(TextureSlot::Anisotropy).empty() ? 0.0f : 1.0f);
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
        t.ids[i] = cache.get(m.textures[i]);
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
    k.set(ShaderFeature::MaterialSpecular, specularOn(m));
    k.set(ShaderFeature::HasClearcoatNormalMap, t[TextureSlot::ClearcoatNormal] != 0);
    k.set(ShaderFeature::MaterialAnisotropy, anisotropyOn(m));
    return k;
}

void bindMaterialTextures(const MaterialTextures& t)
{
    for (size_t i = 0; i < kTextureSlotCount; ++i)
        if (t.ids[i])
            glBindTextureUnit(GLuint(textureSlotUnit(i)), t.ids[i]);
    if (t.occlusion)
        glBindTextureUnit(kUnitOcclusion, t.occlusion);
}

} // namespace lookbench::render
