#include "material/material_parameters.h"

#include <array>

namespace lookbench {
namespace {

constexpr MaterialParameter number(const char* key, const char* label, double min, double max, double uiMin,
                                   double uiMax, int decimals, float Material::*field)
{
    return {key, label, ParameterKind::Number, min, max, uiMin, uiMax, decimals, field};
}

constexpr MaterialParameter integer(const char* key, double min, double max, int Material::*field)
{
    MaterialParameter p{key, "", ParameterKind::Integer, min, max, min, max, 0};
    p.integer = field;
    return p;
}

constexpr MaterialParameter boolean(const char* key, const char* label, bool Material::*field)
{
    MaterialParameter p{key, label, ParameterKind::Boolean, 0, 1, 0, 1, 0};
    p.boolean = field;
    return p;
}

constexpr MaterialParameter colour(const char* key, const char* label, glm::vec3 Material::*field)
{
    MaterialParameter p{key, label, ParameterKind::Colour, 0, 1, 0, 1, 3};
    p.colour = field;
    return p;
}

constexpr MaterialParameter vec2(const char* key, const char* label, double min, double max, double uiMin,
                                 double uiMax, int decimals, glm::vec2 Material::*field)
{
    MaterialParameter p{key, label, ParameterKind::Vec2, min, max, uiMin, uiMax, decimals};
    p.vec2 = field;
    return p;
}

//                key                  label                min    max     ui range       decimals
const std::array kParameters = {
    colour("baseColor", "Base colour", &Material::baseColor),
    number("metallic", "Metallic", 0.0, 1.0, 0.0, 1.0, 3, &Material::metallic),
    number("roughness", "Roughness", 0.0, 1.0, 0.0, 1.0, 3, &Material::roughness),
    number("aoStrength", "AO strength", 0.0, 1.0, 0.0, 1.0, 3, &Material::aoStrength),
    number("normalStrength", "Normal strength", 0.0, 8.0, 0.0, 4.0, 3, &Material::normalStrength),
    number("parallaxScale", "Parallax scale", 0.0, 0.25, 0.0, 0.2, 4, &Material::parallaxScale),
    integer("parallaxMinSteps", 1, 256, &Material::parallaxMinSteps),
    integer("parallaxMaxSteps", 1, 256, &Material::parallaxMaxSteps),
    boolean("parallaxShadows", "Self-shadowing", &Material::parallaxShadows),
    colour("emissiveColor", "Emissive colour", &Material::emissiveColor),
    number("emissiveStrength", "Emissive strength", 0.0, 1000.0, 0.0, 100.0, 2, &Material::emissiveStrength),
    number("ior", "IOR", 1.0, 4.0, 1.0, 3.0, 3, &Material::ior),
    number("transmission", "", 0.0, 1.0, 0.0, 1.0, 3, &Material::transmission),
    number("specularOcclusion", "", 0.0, 1.0, 0.0, 1.0, 3, &Material::specularOcclusion),
    vec2("uvTiling", "Tiling", 1e-3, 1000.0, 0.01, 64.0, 2, &Material::uvTiling),
    vec2("uvOffset", "", -1000.0, 1000.0, -1.0, 1.0, 3, &Material::uvOffset),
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
