#pragma once
// The one mapping between a glTF material's factors and ours, driven by the parameter table: each
// row of material/material_parameters.h says where glTF keeps it (a core property or an extension
// member), glTF's default and any conversion. Read by the model loader (gltf_materials) and the
// material import (material_gltf_import) alike, each value clamped to its parameter's valid range
// with a note when it had to be; written by the export (material_gltf). Our own extras and the
// textures with their bindings stay with each caller: the loader binds the file's textures, the
// import copies them to files, the export copies them beside the .gltf.

#include "gltf/tinygltf_include.h"
#include "material/material.h"
#include "material/material_parameters.h"

#include <string>
#include <string_view>
#include <vector>

namespace lookbench {

// The glTF extensions the mapping reads: those the table names.
bool isGltfFactorExtension(const std::string& name);

// Whether the mapping reaches core material property `path` for a parameter of `kind` (a number for
// Number, a number array for Colour).
bool isGltfCoreProperty(std::string_view path, ParameterKind kind);

// `g`'s factors written into `out` (fields glTF has no word for are left as they are). Values out of
// range are clamped and noted in *notes as "<what>: <name> <value> is outside [lo, hi]; <used> used".
void mapGltfFactors(const tinygltf::Material& g, const std::string& what, Material& out,
                    std::vector<std::string>* notes);

// `m`'s factors written into `out`, the inverse of mapGltfFactors; the extensions written are
// appended to *extensionsUsed in table order. glTF's defaults are left out: tinygltf omits core ones
// itself (and a texture info's numbers without its texture), an extension with nothing else is
// not written.
void writeGltfFactors(const Material& m, tinygltf::Material& out, std::vector<std::string>* extensionsUsed);

// glTF's alphaMode, baseColorFactor's alpha and alphaCutoff into our alphaMode, opacity and
// alphaCutoff (part of mapGltfFactors), and back (part of writeGltfFactors, after the base colour).
void mapGltfAlpha(const tinygltf::Material& g, Material& out);
void writeGltfAlpha(const Material& m, tinygltf::Material& out);

} // namespace lookbench
