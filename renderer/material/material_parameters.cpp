#include "material/material_parameters.h"

#include <array>

namespace lookbench {
namespace {

constexpr MaterialParameter number(const char* key, const char* label, double min, double max, double uiMin,
                                   double uiMax, int decimals, float Material::*field, GltfMapping gltf)
{
    MaterialParameter p{key, label, ParameterKind::Number, min, max, uiMin, uiMax, decimals, field};
    p.gltf = gltf;
    return p;
}

constexpr MaterialParameter integer(const char* key, double min, double max, int Material::*field, GltfMapping gltf)
{
    MaterialParameter p{key, "", ParameterKind::Integer, min, max, min, max, 0};
    p.integer = field;
    p.gltf = gltf;
    return p;
}

constexpr MaterialParameter boolean(const char* key, const char* label, bool Material::*field, GltfMapping gltf)
{
    MaterialParameter p{key, label, ParameterKind::Boolean, 0, 1, 0, 1, 0};
    p.boolean = field;
    p.gltf = gltf;
    return p;
}

constexpr MaterialParameter colour(const char* key, const char* label, glm::vec3 Material::*field, GltfMapping gltf)
{
    MaterialParameter p{key, label, ParameterKind::Colour, 0, 1, 0, 1, 3};
    p.colour = field;
    p.gltf = gltf;
    return p;
}

constexpr MaterialParameter vec2(const char* key, const char* label, double min, double max, double uiMin,
                                 double uiMax, int decimals, glm::vec2 Material::*field, GltfMapping gltf)
{
    MaterialParameter p{key, label, ParameterKind::Vec2, min, max, uiMin, uiMax, decimals};
    p.vec2 = field;
    p.gltf = gltf;
    return p;
}

// The glTF column. Every row names one, so no parameter is left out of glTF by forgetting it.
constexpr GltfMapping gltfCore(const char* path, double absent, GltfConversion conversion = GltfConversion::None)
{
    return {GltfPlace::Core, path, "", absent, conversion};
}

constexpr GltfMapping gltfExtension(const char* name, const char* key, double absent,
                                    GltfConversion conversion = GltfConversion::None)
{
    return {GltfPlace::Extension, name, key, absent, conversion};
}

// A row of a layered lobe's section rather than the base factors.
constexpr MaterialParameter inLobe(MaterialLobe lobe, MaterialParameter p)
{
    p.lobe = lobe;
    return p;
}

constexpr GltfMapping gltfExtras{GltfPlace::Extras};
constexpr GltfMapping noGltf{GltfPlace::None};

// Each row: key, label, valid range, ui range, decimals, field, then where glTF keeps it. glTF keeps
// occlusion strength and normal scale on their texture infos, so they travel with a bound texture.
const std::array kParameters = {
    colour("baseColor", "Base colour", &Material::baseColor,
           gltfCore("pbrMetallicRoughness.baseColorFactor", 1.0, GltfConversion::RgbOfRgba)),
    number("metallic", "Metallic", 0.0, 1.0, 0.0, 1.0, 3, &Material::metallic,
           gltfCore("pbrMetallicRoughness.metallicFactor", 1.0)),
    number("roughness", "Roughness", 0.0, 1.0, 0.0, 1.0, 3, &Material::roughness,
           gltfCore("pbrMetallicRoughness.roughnessFactor", 1.0)),
    number("aoStrength", "AO strength", 0.0, 1.0, 0.0, 1.0, 3, &Material::aoStrength,
           gltfCore("occlusionTexture.strength", 1.0)),
    number("normalStrength", "Normal strength", 0.0, 8.0, 0.0, 4.0, 3, &Material::normalStrength,
           gltfCore("normalTexture.scale", 1.0)),
    number("parallaxScale", "Parallax scale", 0.0, 0.25, 0.0, 0.2, 4, &Material::parallaxScale, gltfExtras),
    integer("parallaxMinSteps", 1, 256, &Material::parallaxMinSteps, gltfExtras),
    integer("parallaxMaxSteps", 1, 256, &Material::parallaxMaxSteps, gltfExtras),
    boolean("parallaxShadows", "Self-shadowing", &Material::parallaxShadows, gltfExtras),
    colour("emissiveColor", "Emissive colour", &Material::emissiveColor, gltfCore("emissiveFactor", 0.0)),
    number("emissiveStrength", "Emissive strength", 0.0, 1000.0, 0.0, 100.0, 2, &Material::emissiveStrength,
           gltfExtension("KHR_materials_emissive_strength", "emissiveStrength", 1.0)),
    number("ior", "IOR", 1.0, 4.0, 1.0, 3.0, 3, &Material::ior,
           gltfExtension("KHR_materials_ior", "ior", 1.5, GltfConversion::ZeroIsMax)),
    number("transmission", "", 0.0, 1.0, 0.0, 1.0, 3, &Material::transmission,
           gltfExtension("KHR_materials_transmission", "transmissionFactor", 0.0)),
    number("specularOcclusion", "", 0.0, 1.0, 0.0, 1.0, 3, &Material::specularOcclusion, gltfExtras),
    // Layered lobes (schema 2), glTF's names and defaults: a lobe at its default is off and costs nothing.
    inLobe(MaterialLobe::Clearcoat,
           number("clearcoat", "Coat", 0.0, 1.0, 0.0, 1.0, 3, &Material::clearcoat,
                  gltfExtension("KHR_materials_clearcoat", "clearcoatFactor", 0.0))),
    inLobe(MaterialLobe::Clearcoat,
           number("clearcoatRoughness", "Coat roughness", 0.0, 1.0, 0.0, 1.0, 3, &Material::clearcoatRoughness,
                  gltfExtension("KHR_materials_clearcoat", "clearcoatRoughnessFactor", 0.0))),
    inLobe(MaterialLobe::Sheen, colour("sheenColor", "Sheen colour", &Material::sheenColor,
                                       gltfExtension("KHR_materials_sheen", "sheenColorFactor", 0.0))),
    inLobe(MaterialLobe::Sheen,
           number("sheenRoughness", "Sheen roughness", 0.0, 1.0, 0.0, 1.0, 3, &Material::sheenRoughness,
                  gltfExtension("KHR_materials_sheen", "sheenRoughnessFactor", 0.0))),
    inLobe(MaterialLobe::Specular, number("specular", "Specular", 0.0, 1.0, 0.0, 1.0, 3, &Material::specular,
                                          gltfExtension("KHR_materials_specular", "specularFactor", 1.0))),
    inLobe(MaterialLobe::Specular, colour("specularColor", "Specular colour", &Material::specularColor,
                                          gltfExtension("KHR_materials_specular", "specularColorFactor", 1.0))),
    // UV tiling and offset travel as KHR_texture_transform on each texture binding, with the textures.
    vec2("uvTiling", "Tiling", 1e-3, 1000.0, 0.01, 64.0, 2, &Material::uvTiling, noGltf),
    vec2("uvOffset", "", -1000.0, 1000.0, -1.0, 1.0, 3, &Material::uvOffset, noGltf),
};

} // namespace

std::span<const MaterialParameter> materialParameters()
{
    return kParameters;
}

const MaterialParameter* findMaterialParameter(std::string_view key)
{
    for (const MaterialParameter& p : kParameters)
        if (key == p.key)
            return &p;
    return nullptr;
}

} // namespace lookbench
