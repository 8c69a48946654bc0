#include "gltf/gltf_material_factors.h"

#include "gltf/gltf_iridescence.h"

#include "material/material_json.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace lookbench {
namespace {

// glTF 2.0's core material numbers a parameter may live in, by the table's path; const or not, as
// the reader or the writer needs. Extensions need no such list: they are tinygltf::Value maps.
template <typename GltfMaterial>
auto coreNumber(GltfMaterial& g, std::string_view path) -> decltype(&g.alphaCutoff)
{
    if (path == "pbrMetallicRoughness.metallicFactor")
        return &g.pbrMetallicRoughness.metallicFactor;
    if (path == "pbrMetallicRoughness.roughnessFactor")
        return &g.pbrMetallicRoughness.roughnessFactor;
    if (path == "occlusionTexture.strength")
        return &g.occlusionTexture.strength;
    if (path == "normalTexture.scale")
        return &g.normalTexture.scale;
    return nullptr;
}

template <typename GltfMaterial>
auto coreArray(GltfMaterial& g, std::string_view path) -> decltype(&g.emissiveFactor)
{
    if (path == "pbrMetallicRoughness.baseColorFactor")
        return &g.pbrMetallicRoughness.baseColorFactor;
    if (path == "emissiveFactor")
        return &g.emissiveFactor;
    return nullptr;
}

const tinygltf::Value* extensionMember(const tinygltf::ExtensionMap& extensions, const char* extension,
                                       const char* key)
{
    const auto it = extensions.find(extension);
    if (it == extensions.end() || !it->second.IsObject() || !it->second.Has(key))
        return nullptr;
    return &it->second.Get(key);
}

// How a note names the value: as glTF's JSON does, less the pbrMetallicRoughness object
// ("metallicFactor", "normalTexture.scale", "ior").
std::string_view noteName(const GltfMapping& gltf)
{
    if (gltf.place == GltfPlace::Extension)
        return gltf.key;
    constexpr std::string_view pbr = "pbrMetallicRoughness.";
    std::string_view path = gltf.where;
    if (path.starts_with(pbr))
        path.remove_prefix(pbr.size());
    return path;
}

class FactorReader {
public:
    FactorReader(const tinygltf::Material& g, const std::string& what, std::vector<std::string>* notes)
        : m_g(g), m_what(what), m_notes(notes)
    {
    }

    void read(const MaterialParameter& p, Material& out)
    {
        if (p.gltf.place == GltfPlace::Core)
            readCore(p, out);
        else if (p.gltf.place == GltfPlace::Extension)
            readExtension(p, out);
    }

private:
    // tinygltf fills an absent core factor with glTF's default; one of the wrong length is left alone.
    void readCore(const MaterialParameter& p, Material& out)
    {
        if (p.kind == ParameterKind::Number) {
            if (const double* v = coreNumber(m_g, p.gltf.where))
                out.*p.number = scalar(p, *v);
        } else if (p.kind == ParameterKind::Colour) {
            const std::vector<double>* v = coreArray(m_g, p.gltf.where);
            const size_t length = p.gltf.conversion == GltfConversion::RgbOfRgba ? 4 : 3;
            if (v && v->size() == length)
                for (int c = 0; c < 3; ++c)
                    (out.*p.colour)[c] = scalar(p, (*v)[size_t(c)]);
        }
    }

    // An absent extension, member or one of the wrong type means glTF's default.
    void readExtension(const MaterialParameter& p, Material& out)
    {
        const tinygltf::Value* v = extensionMember(m_g.extensions, p.gltf.where, p.gltf.key);
        if (p.kind == ParameterKind::Number) {
            if (!v || !v->IsNumber()) { // glTF's default, which may be infinite (attenuationDistance)
                out.*p.number = float(p.gltf.absent);
                return;
            }
            const double value = v->GetNumberAsDouble();
            const bool infinite = value == 0.0 && p.gltf.conversion == GltfConversion::ZeroIsMax;
            out.*p.number = infinite ? float(p.max) : scalar(p, value);
        } else if (p.kind == ParameterKind::Colour) {
            glm::vec3 colour(float(p.gltf.absent));
            if (v && v->IsArray() && v->ArrayLen() == 3 && v->Get(0).IsNumber() && v->Get(1).IsNumber() &&
                v->Get(2).IsNumber())
                for (int c = 0; c < 3; ++c)
                    colour[c] = scalar(p, v->Get(c).GetNumberAsDouble());
            out.*p.colour = colour;
        }
    }

    // `value` clamped to the parameter's valid range; a non-finite value means glTF's default.
    float scalar(const MaterialParameter& p, double value)
    {
        if (!std::isfinite(value)) {
            note(p, value, float(p.gltf.absent));
            return float(p.gltf.absent);
        }
        const double kept = std::clamp(value, p.min, p.max);
        if (kept != value)
            note(p, value, float(kept));
        return float(kept);
    }

    void note(const MaterialParameter& p, double value, float used)
    {
        if (!m_notes)
            return;
        std::ostringstream s;
        s << m_what << ": " << noteName(p.gltf) << " " << value << " is outside [" << p.min << ", " << p.max
          << "]; " << used << " used";
        m_notes->push_back(s.str());
    }

    const tinygltf::Material& m_g;
    const std::string& m_what;
    std::vector<std::string>* m_notes;
};

// A parameter's value as glTF numbers: one, or a colour's three (four with alpha 1 for RgbOfRgba).
std::vector<double> gltfNumbers(const Material& m, const MaterialParameter& p)
{
    if (p.kind == ParameterKind::Number)
        return {shortestDouble(m.*p.number)};
    const glm::vec3& c = m.*p.colour;
    std::vector<double> numbers = {shortestDouble(c.r), shortestDouble(c.g), shortestDouble(c.b)};
    if (p.gltf.conversion == GltfConversion::RgbOfRgba)
        numbers.push_back(1.0);
    return numbers;
}

bool isGltfDefault(const Material& m, const MaterialParameter& p)
{
    const float absent = float(p.gltf.absent);
    if (p.kind == ParameterKind::Number)
        return m.*p.number == absent;
    return m.*p.colour == glm::vec3(absent);
}

} // namespace

bool isGltfFactorExtension(const std::string& name)
{
    return std::any_of(materialParameters().begin(), materialParameters().end(), [&](const MaterialParameter& p) {
        return p.gltf.place == GltfPlace::Extension && name == p.gltf.where;
    });
}

bool isGltfCoreProperty(std::string_view path, ParameterKind kind)
{
    const tinygltf::Material probe;
    if (kind == ParameterKind::Number)
        return coreNumber(probe, path) != nullptr;
    return kind == ParameterKind::Colour && coreArray(probe, path) != nullptr;
}

void mapGltfFactors(const tinygltf::Material& g, const std::string& what, Material& out,
                    std::vector<std::string>* notes)
{
    FactorReader reader(g, what, notes);
    for (const MaterialParameter& p : materialParameters())
        reader.read(p, out);
    mapGltfAlpha(g, out);
    mapGltfIridescenceThickness(g, what, out, notes); // two glTF members for one parameter
}

void mapGltfAlpha(const tinygltf::Material& g, Material& out)
{
    // An invalid mode is OPAQUE (the model loader warns about it); values outside [0, 1] are clamped.
    out.alphaMode = g.alphaMode == "MASK"    ? AlphaMode::Mask
                    : g.alphaMode == "BLEND" ? AlphaMode::Blend
                                             : AlphaMode::Opaque;
    const std::vector<double>& base = g.pbrMetallicRoughness.baseColorFactor;
    const auto unit = [](double v, double otherwise) {
        return std::isfinite(v) ? float(std::clamp(v, 0.0, 1.0)) : float(otherwise);
    };
    out.opacity = base.size() == 4 ? unit(base[3], 1.0) : 1.0f;
    out.alphaCutoff = unit(g.alphaCutoff, 0.5);
}

void writeGltfAlpha(const Material& m, tinygltf::Material& out)
{
    // OPAQUE ignores alpha and the cutoff: they are written only where the mode reads them (the
    // validator flags an alphaCutoff outside MASK), so an opaque material's export says nothing of them.
    if (m.alphaMode == AlphaMode::Opaque)
        return;
    out.alphaMode = m.alphaMode == AlphaMode::Mask ? "MASK" : "BLEND";
    std::vector<double>& base = out.pbrMetallicRoughness.baseColorFactor;
    if (base.size() == 4)
        base[3] = shortestDouble(std::clamp(m.opacity, 0.0f, 1.0f));
    if (m.alphaMode == AlphaMode::Mask)
        out.alphaCutoff = shortestDouble(m.alphaCutoff);
}

void writeGltfFactors(const Material& m, tinygltf::Material& out, std::vector<std::string>* extensionsUsed)
{
    std::vector<std::pair<std::string, tinygltf::Value::Object>> extensions; // in table order
    for (const MaterialParameter& p : materialParameters()) {
        if (p.gltf.place != GltfPlace::Core && p.gltf.place != GltfPlace::Extension)
            continue; // no glTF word, or our extras (the export writes those)
        if (p.kind != ParameterKind::Number && p.kind != ParameterKind::Colour)
            continue; // glTF factors are numbers and colours (the table's test holds every row to that)
        const std::vector<double> numbers = gltfNumbers(m, p);
        if (p.gltf.place == GltfPlace::Core) {
            if (double* v = coreNumber(out, p.gltf.where); v && numbers.size() == 1)
                *v = numbers[0];
            else if (std::vector<double>* a = coreArray(out, p.gltf.where); a && numbers.size() > 1)
                *a = numbers;
        } else if (p.gltf.place == GltfPlace::Extension && !isGltfDefault(m, p)) {
            auto it = std::find_if(extensions.begin(), extensions.end(),
                                   [&](const auto& e) { return e.first == p.gltf.where; });
            if (it == extensions.end())
                it = extensions.insert(extensions.end(), {p.gltf.where, {}});
            tinygltf::Value::Array array;
            for (double n : numbers)
                array.emplace_back(n);
            it->second[p.gltf.key] = numbers.size() == 1 ? tinygltf::Value(numbers[0]) : tinygltf::Value(array);
        }
    }
    for (auto& [name, members] : extensions) {
        out.extensions[name] = tinygltf::Value(std::move(members));
        extensionsUsed->push_back(name);
    }
    writeGltfIridescenceThickness(m, out, extensionsUsed);
    writeGltfAlpha(m, out);
}

} // namespace lookbench
