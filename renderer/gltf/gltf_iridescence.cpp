#include "gltf/gltf_iridescence.h"

#include "material/material_json.h"
#include "material/material_parameters.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace lookbench {
namespace {

constexpr const char* kMemberNames[2] = {"iridescenceThicknessMinimum", "iridescenceThicknessMaximum"};

} // namespace

void mapGltfIridescenceThickness(const tinygltf::Material& g, const std::string& what, Material& out,
                                 std::vector<std::string>* notes)
{
    const Material defaults;
    const MaterialParameter* p = findMaterialParameter("iridescenceThickness");
    out.iridescenceThickness = defaults.iridescenceThickness;
    const auto it = g.extensions.find(kGltfIridescence);
    if (it == g.extensions.end() || !it->second.IsObject())
        return;
    for (int i = 0; i < 2; ++i) {
        if (!it->second.Has(kMemberNames[i]))
            continue;
        const tinygltf::Value& v = it->second.Get(kMemberNames[i]);
        const double value = v.IsNumber() ? v.GetNumberAsDouble() : std::nan("");
        const bool finite = std::isfinite(value);
        const double kept = finite ? std::clamp(value, p->min, p->max) : double(defaults.iridescenceThickness[i]);
        if ((!finite || kept != value) && notes) {
            std::ostringstream s;
            s << what << ": " << kMemberNames[i] << " ";
            if (finite)
                s << value << " is outside [" << p->min << ", " << p->max << "]";
            else
                s << "is not a finite number";
            s << "; " << kept << " used";
            notes->push_back(s.str());
        }
        out.iridescenceThickness[i] = float(kept);
    }
}

void writeGltfIridescenceThickness(const Material& m, tinygltf::Material& out, std::vector<std::string>* extensionsUsed)
{
    const Material defaults;
    if (m.iridescenceThickness == defaults.iridescenceThickness)
        return;
    auto it = out.extensions.find(kGltfIridescence);
    if (it == out.extensions.end()) {
        it = out.extensions.emplace(kGltfIridescence, tinygltf::Value(tinygltf::Value::Object())).first;
        extensionsUsed->push_back(kGltfIridescence);
    }
    tinygltf::Value::Object members = it->second.Get<tinygltf::Value::Object>();
    for (int i = 0; i < 2; ++i)
        if (m.iridescenceThickness[i] != defaults.iridescenceThickness[i])
            members[kMemberNames[i]] = tinygltf::Value(shortestDouble(m.iridescenceThickness[i]));
    it->second = tinygltf::Value(std::move(members));
}

} // namespace lookbench
