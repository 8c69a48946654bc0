#include "gltf/gltf_material_factors.h"

#include "material/material_parameters.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace lookbench {
namespace {

const tinygltf::Value* extensionMember(const tinygltf::ExtensionMap& extensions, const char* extension,
                                       const char* key)
{
    const auto it = extensions.find(extension);
    if (it == extensions.end() || !it->second.IsObject() || !it->second.Has(key))
        return nullptr;
    return &it->second.Get(key);
}

class FactorMapper {
public:
    FactorMapper(const std::string& what, std::vector<std::string>* notes) : m_what(what), m_notes(notes) {}

    // `value` for parameter `key`, clamped to its valid range; a non-finite value keeps `fallback`.
    float scalar(const char* key, const char* gltfName, double value, float fallback)
    {
        const MaterialParameter* p = findMaterialParameter(key);
        if (!std::isfinite(value)) {
            note(gltfName, value, p, fallback);
            return fallback;
        }
        const double kept = std::clamp(value, p->min, p->max);
        if (kept != value)
            note(gltfName, value, p, float(kept));
        return float(kept);
    }

private:
    void note(const char* gltfName, double value, const MaterialParameter* p, float used)
    {
        if (!m_notes)
            return;
        std::ostringstream s;
        s << m_what << ": " << gltfName << " " << value << " is outside [" << p->min << ", " << p->max << "]; "
          << used << " used";
        m_notes->push_back(s.str());
    }

    const std::string& m_what;
    std::vector<std::string>* m_notes;
};

} // namespace

bool isGltfFactorExtension(const std::string& name)
{
    return name == "KHR_materials_emissive_strength" || name == "KHR_materials_ior" ||
           name == "KHR_materials_transmission";
}

void mapGltfFactors(const tinygltf::Material& g, const std::string& what, Material& out, std::vector<std::string>* notes)
{
    FactorMapper f(what, notes);
    const auto& pbr = g.pbrMetallicRoughness;
    if (pbr.baseColorFactor.size() == 4)
        for (int c = 0; c < 3; ++c)
            out.baseColor[c] = f.scalar("baseColor", "baseColorFactor", pbr.baseColorFactor[size_t(c)], 1.0f);
    out.metallic = f.scalar("metallic", "metallicFactor", pbr.metallicFactor, 1.0f);
    out.roughness = f.scalar("roughness", "roughnessFactor", pbr.roughnessFactor, 1.0f);
    out.aoStrength = f.scalar("aoStrength", "occlusionTexture.strength", g.occlusionTexture.strength, 1.0f);
    out.normalStrength = f.scalar("normalStrength", "normalTexture.scale", g.normalTexture.scale, 1.0f);
    if (g.emissiveFactor.size() == 3)
        for (int c = 0; c < 3; ++c)
            out.emissiveColor[c] = f.scalar("emissiveColor", "emissiveFactor", g.emissiveFactor[size_t(c)], 0.0f);
    out.emissiveStrength = 1.0f;
    if (const auto* v = extensionMember(g.extensions, "KHR_materials_emissive_strength", "emissiveStrength"))
        if (v->IsNumber())
            out.emissiveStrength = f.scalar("emissiveStrength", "emissiveStrength", v->GetNumberAsDouble(), 1.0f);
    if (const auto* v = extensionMember(g.extensions, "KHR_materials_ior", "ior"); v && v->IsNumber()) {
        // 0 is the extension's "infinite" IOR (F0 = 1): the highest our material holds stands for it.
        const double ior = v->GetNumberAsDouble();
        out.ior = ior == 0.0 ? float(findMaterialParameter("ior")->max) : f.scalar("ior", "ior", ior, 1.5f);
    }
    out.transmission = 0.0f;
    if (const auto* v = extensionMember(g.extensions, "KHR_materials_transmission", "transmissionFactor"))
        if (v->IsNumber())
            out.transmission = f.scalar("transmission", "transmissionFactor", v->GetNumberAsDouble(), 0.0f);
}

} // namespace lookbench
