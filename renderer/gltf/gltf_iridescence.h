#pragma once
// KHR_materials_iridescence's thickness range: two glTF members (iridescenceThicknessMinimum and
// Maximum, nm) for our one parameter iridescenceThickness = [minimum, maximum], which the parameter
// table's one-member rows cannot carry. Part of mapGltfFactors / writeGltfFactors, so the model loader,
// the material import and the export share it (docs/lobe-iridescence.md).

#include "gltf/tinygltf_include.h"
#include "material/material.h"

#include <string>
#include <vector>

namespace lookbench {

constexpr const char* kGltfIridescence = "KHR_materials_iridescence";

// Absent members take glTF's defaults (100 and 400); a non-number or non-finite one the default with a
// note; values outside [0, 1e5] are clamped with a note ("<what>: iridescenceThicknessMaximum ...").
void mapGltfIridescenceThickness(const tinygltf::Material& g, const std::string& what, Material& out,
                                 std::vector<std::string>* notes);

// Writes the members that differ from glTF's defaults into the extension (made and listed in
// *extensionsUsed if the factors left none).
void writeGltfIridescenceThickness(const Material& m, tinygltf::Material& out, std::vector<std::string>* extensionsUsed);

} // namespace lookbench
