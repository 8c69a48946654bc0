#include "material/material_parameters.h"

#include <algorithm>
#include <array>
#include <limits>

namespace lookbench {
namespace {

constexpr MaterialParameter number(const char* key, const char* label, double min, double max, double uiMin,
                                   double uiMax, int decimals, float Material::*field, GltfMapping gltf,
                                   MaterialXMapping mtlx)
{
    MaterialParameter p{key, label, ParameterKind::Number, min, max, uiMin, uiMax, decimals, field};
    p.gltf = gltf;
    p.mtlx = mtlx;
    return p;
}

constexpr MaterialParameter integer(const char* key, double min, double max, int Material::*field, GltfMapping gltf,
                                    MaterialXMapping mtlx)
{
    MaterialParameter p{key, "", ParameterKind::Integer, min, max, min, max, 0};
    p.integer = field;
    p.gltf = gltf;
    p.mtlx = mtlx;
    return p;
}

constexpr MaterialParameter integer(const char* key, const char* label, double min, double max, int Material::*field,
                                    GltfMapping gltf, MaterialXMapping mtlx)
{
    MaterialParameter p = integer(key, min, max, field, gltf, mtlx);
    p.label = label;
    return p;
}

constexpr MaterialParameter boolean(const char* key, const char* label, bool Material::*field, GltfMapping gltf,
                                    MaterialXMapping mtlx)
{
    MaterialParameter p{key, label, ParameterKind::Boolean, 0, 1, 0, 1, 0};
    p.boolean = field;
    p.gltf = gltf;
    p.mtlx = mtlx;
    return p;
}

constexpr MaterialParameter colour(const char* key, const char* label, glm::vec3 Material::*field, GltfMapping gltf,
                                   MaterialXMapping mtlx, double max = 1.0)
{
    MaterialParameter p{key, label, ParameterKind::Colour, 0, max, 0, 1, 3};
    p.colour = field;
    p.gltf = gltf;
    p.mtlx = mtlx;
    return p;
}

constexpr MaterialParameter vec2(const char* key, const char* label, double min, double max, double uiMin, double uiMax,
                                 int decimals, glm::vec2 Material::*field, GltfMapping gltf, MaterialXMapping mtlx)
{
    MaterialParameter p{key, label, ParameterKind::Vec2, min, max, uiMin, uiMax, decimals};
    p.vec2 = field;
    p.gltf = gltf;
    p.mtlx = mtlx;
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

// The MaterialX column (OpenPBR's input names). Every row names one too.
constexpr MaterialXMapping mtlxSurface(const char* input)
{
    return {MaterialXPlace::Surface, input, ""};
}

constexpr MaterialXMapping mtlxNodeInput(const char* node, const char* input)
{
    return {MaterialXPlace::NodeInput, input, node};
}

constexpr MaterialXMapping mtlxAttribute{MaterialXPlace::Attribute};
constexpr MaterialXMapping mtlxUvTransform{MaterialXPlace::UvTransform};
constexpr MaterialXMapping mtlxCustom{MaterialXPlace::Custom};
constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr MaterialXMapping mtlxAnisotropy{MaterialXPlace::Anisotropy};

// Each row: key, label, valid range, ui range, decimals, field, then where glTF and MaterialX keep it. glTF keeps
// occlusion strength and normal scale on their texture infos, so they travel with a bound texture.
const std::array kParameters = {
    colour("baseColor", "Base colour", &Material::baseColor,
           gltfCore("pbrMetallicRoughness.baseColorFactor", 1.0, GltfConversion::RgbOfRgba), mtlxSurface("base_color")),
    number("metallic", "Metallic", 0.0, 1.0, 0.0, 1.0, 3, &Material::metallic,
           gltfCore("pbrMetallicRoughness.metallicFactor", 1.0), mtlxSurface("base_metalness")),
    number("roughness", "Roughness", 0.0, 1.0, 0.0, 1.0, 3, &Material::roughness,
           gltfCore("pbrMetallicRoughness.roughnessFactor", 1.0), mtlxSurface("specular_roughness")),
    number("aoStrength", "AO strength", 0.0, 1.0, 0.0, 1.0, 3, &Material::aoStrength,
           gltfCore("occlusionTexture.strength", 1.0), mtlxAttribute),
    number("normalStrength", "Normal strength", 0.0, 8.0, 0.0, 4.0, 3, &Material::normalStrength,
           gltfCore("normalTexture.scale", 1.0), mtlxNodeInput("normalmap", "scale")),
    number("parallaxScale", "Parallax scale", 0.0, 0.25, 0.0, 0.2, 4, &Material::parallaxScale, gltfExtras,
           mtlxAttribute),
    integer("parallaxMinSteps", "Parallax min steps", 1, 256, &Material::parallaxMinSteps, gltfExtras, mtlxAttribute),
    integer("parallaxMaxSteps", "Parallax max steps", 1, 256, &Material::parallaxMaxSteps, gltfExtras, mtlxAttribute),
    boolean("parallaxShadows", "Self-shadowing", &Material::parallaxShadows, gltfExtras, mtlxAttribute),
    colour("emissiveColor", "Emissive colour", &Material::emissiveColor, gltfCore("emissiveFactor", 0.0),
           mtlxSurface("emission_color")),
    number("emissiveStrength", "Emissive strength", 0.0, 1000.0, 0.0, 100.0, 2, &Material::emissiveStrength,
           gltfExtension("KHR_materials_emissive_strength", "emissiveStrength", 1.0),
           mtlxSurface("emission_luminance")),
    number("ior", "IOR", 1.0, 4.0, 1.0, 3.0, 3, &Material::ior,
           gltfExtension("KHR_materials_ior", "ior", 1.5, GltfConversion::ZeroIsMax), mtlxSurface("specular_ior")),
    number("transmission", "Transmission", 0.0, 1.0, 0.0, 1.0, 3, &Material::transmission,
           gltfExtension("KHR_materials_transmission", "transmissionFactor", 0.0), mtlxSurface("transmission_weight")),
    number("specularOcclusion", "Specular occlusion", 0.0, 1.0, 0.0, 1.0, 3, &Material::specularOcclusion, gltfExtras,
           mtlxAttribute),
    // Layered lobes (schema 2), glTF's names and defaults: a lobe at its default is off and costs nothing.
    inLobe(MaterialLobe::Clearcoat,
           number("clearcoat", "Coat", 0.0, 1.0, 0.0, 1.0, 3, &Material::clearcoat,
                  gltfExtension("KHR_materials_clearcoat", "clearcoatFactor", 0.0), mtlxSurface("coat_weight"))),
    inLobe(MaterialLobe::Clearcoat,
           number("clearcoatRoughness", "Coat roughness", 0.0, 1.0, 0.0, 1.0, 3, &Material::clearcoatRoughness,
                  gltfExtension("KHR_materials_clearcoat", "clearcoatRoughnessFactor", 0.0), mtlxSurface("coat_roughness"))),
    inLobe(MaterialLobe::Sheen, colour("sheenColor", "Sheen colour", &Material::sheenColor,
                                       gltfExtension("KHR_materials_sheen", "sheenColorFactor", 0.0),
                                       mtlxSurface("fuzz_color"))),
    inLobe(MaterialLobe::Sheen,
           number("sheenRoughness", "Sheen roughness", 0.0, 1.0, 0.0, 1.0, 3, &Material::sheenRoughness,
                  gltfExtension("KHR_materials_sheen", "sheenRoughnessFactor", 0.0), mtlxSurface("fuzz_roughness"))),
    inLobe(MaterialLobe::Specular, number("specular", "Specular", 0.0, 1.0, 0.0, 1.0, 3, &Material::specular,
                                          gltfExtension("KHR_materials_specular", "specularFactor", 1.0), mtlxSurface("specular_weight"))),
    inLobe(MaterialLobe::Specular, colour("specularColor", "Specular colour", &Material::specularColor,
                                          gltfExtension("KHR_materials_specular", "specularColorFactor", 1.0), mtlxSurface("specular_color"),
                                          // KHR_materials_specular allows factors above 1: F0 = min(F0 * colour, 1).
                                          100.0)),
    // Opacity (docs/opacity.md): glTF keeps them with alphaMode (baseColorFactor's alpha, alphaCutoff),
    // which gltf/gltf_material_factors.cpp maps with the mode; MaterialX's geometry_opacity likewise.
    inLobe(MaterialLobe::Opacity, number("opacity", "Opacity", 0.0, 1.0, 0.0, 1.0, 3, &Material::opacity, noGltf,
                                         mtlxCustom)),
    inLobe(MaterialLobe::Opacity, number("alphaCutoff", "Alpha cutoff", 0.0, 1.0, 0.0, 1.0, 3, &Material::alphaCutoff,
                                         noGltf, mtlxAttribute)),
    // Volume (KHR_materials_volume, docs/lobe-volume.md): an infinite attenuation distance absorbs nothing.
    inLobe(MaterialLobe::Volume, number("thickness", "Thickness", 0.0, 1e6, 0.0, 2.0, 3, &Material::thickness,
                                        gltfExtension("KHR_materials_volume", "thicknessFactor", 0.0), mtlxAttribute)),
    inLobe(MaterialLobe::Volume, colour("attenuationColor", "Attenuation colour", &Material::attenuationColor,
                                        gltfExtension("KHR_materials_volume", "attenuationColor", 1.0), mtlxCustom)),
    inLobe(MaterialLobe::Volume,
           number("attenuationDistance", "Attenuation distance", 1e-4, kInfinity, 0.01, 10.0, 3,
                  &Material::attenuationDistance,
                  gltfExtension("KHR_materials_volume", "attenuationDistance", kInfinity), mtlxCustom)),
    // KHR_materials_anisotropy (docs/lobe-anisotropy.md). MaterialX: OpenPBR parameterises anisotropy
    // differently, so materialx_export.cpp converts the strength and turns the rotation into geometry_tangent.
    inLobe(MaterialLobe::Anisotropy,
           number("anisotropy", "Anisotropy", 0.0, 1.0, 0.0, 1.0, 3, &Material::anisotropy,
                  gltfExtension("KHR_materials_anisotropy", "anisotropyStrength", 0.0), mtlxAnisotropy)),
    inLobe(MaterialLobe::Anisotropy,
           number("anisotropyRotation", "Rotation", -1e4, 1e4, -3.14159265, 3.14159265, 3, &Material::anisotropyRotation,
                  gltfExtension("KHR_materials_anisotropy", "anisotropyRotation", 0.0), mtlxAnisotropy)),
    // KHR_materials_iridescence (docs/lobe-iridescence.md). The thickness range is glTF's two members
    // iridescenceThicknessMinimum / Maximum (gltf_material_factors.cpp maps them with the factors); in
    // MaterialX OpenPBR's thin_film_thickness in micrometres (materialx_export.cpp).
    inLobe(MaterialLobe::Iridescence,
           number("iridescence", "Iridescence", 0.0, 1.0, 0.0, 1.0, 3, &Material::iridescence,
                  gltfExtension("KHR_materials_iridescence", "iridescenceFactor", 0.0), mtlxSurface("thin_film_weight"))),
    inLobe(MaterialLobe::Iridescence,
           number("iridescenceIor", "Film IOR", 1.0, 4.0, 1.0, 2.5, 3, &Material::iridescenceIor,
                  gltfExtension("KHR_materials_iridescence", "iridescenceIor", 1.3), mtlxSurface("thin_film_ior"))),
    inLobe(MaterialLobe::Iridescence,
           vec2("iridescenceThickness", "Film thickness", 0.0, 1e5, 0.0, 1200.0, 0, &Material::iridescenceThickness,
                noGltf, mtlxCustom)),
    // UV tiling and offset travel as KHR_texture_transform on each texture binding, with the textures (in
    // MaterialX: the texcoord transform the image nodes read).
    vec2("uvTiling", "Tiling", 1e-3, 1000.0, 0.01, 64.0, 2, &Material::uvTiling, noGltf, mtlxUvTransform),
    vec2("uvOffset", "Offset", -1000.0, 1000.0, -1.0, 1.0, 3, &Material::uvOffset, noGltf, mtlxUvTransform),
};

} // namespace

double parameterDefault(const MaterialParameter& p, int component)
{
    static const Material defaults{};
    switch (p.kind) {
    case ParameterKind::Number: return double(defaults.*p.number);
    case ParameterKind::Integer: return double(defaults.*p.integer);
    case ParameterKind::Boolean: return (defaults.*p.boolean) ? 1.0 : 0.0;
    case ParameterKind::Colour: return double((defaults.*p.colour)[std::clamp(component, 0, 2)]);
    case ParameterKind::Vec2: return double((defaults.*p.vec2)[std::clamp(component, 0, 1)]);
    }
    return 0.0;
}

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
