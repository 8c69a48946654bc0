#pragma once
// The one mapping from a glTF material's factors to ours, used by the model loader (gltf_materials)
// and the material import (material_gltf_import) alike: base colour, metallic, roughness, occlusion
// strength, normal scale, emissive colour and strength (KHR_materials_emissive_strength), IOR
// (KHR_materials_ior) and transmission (KHR_materials_transmission). Each value is clamped to the
// valid range of its parameter in material/material_parameters.h, with a note when it had to be.
// Textures and their bindings stay with each caller: the loader binds the file's textures, the
// import copies them to files.

#include "gltf/tinygltf_include.h"
#include "material/material.h"

#include <string>
#include <vector>

namespace lookbench {

// The glTF extensions the mapping reads.
bool isGltfFactorExtension(const std::string& name);

// `g`'s factors written into `out` (fields glTF has no word for are left as they are). Values out of
// range are clamped and noted in *notes as "<what>: <name> <value> is outside [lo, hi]; <used> used".
void mapGltfFactors(const tinygltf::Material& g, const std::string& what, Material& out,
                    std::vector<std::string>* notes);

} // namespace lookbench
