#pragma once
// The material in glTF 2.0, for use in other tools and back.
// Export: a UV sphere carrying the material, as <name>.gltf + <name>.bin with the textures copied
// beside it, or as one binary <name>.glb with the textures in its BIN chunk. Images are PNG or JPEG
// (material_gltf_textures.h re-encodes other formats as PNG). The core glTF material gets base colour, metallic/roughness + occlusion (our ORM map is
// glTF's channel layout, so one image serves both), normal (scale = normalStrength), emissive
// (+ KHR_materials_emissive_strength), KHR_materials_ior, KHR_materials_transmission,
// KHR_materials_clearcoat, _sheen, _specular (each lobe's textures in its extension object,
// gltf_lobe_textures.h), _anisotropy (with anisotropyTexture) and KHR_texture_transform for UV
// tiling/offset. Separate roughness / metallic / occlusion maps travel packed as the ORM image
// (material/orm_packing.h). What glTF has no slot for (the height map, parallax settings) goes into
// material.extras.lookbench, which importGltfMaterial() reads back (the height map as a file name,
// heightTexture, beside a .gltf, or as an image index, heightImage, in a .glb). A DirectX normal map is
// exported with its green channel flipped, since glTF normal maps are OpenGL convention.
// Import: material i of a .gltf/.glb becomes a MaterialDocument; embedded images (bufferView or data
// URI) and a separate occlusion map are written as files into an extraction folder.

#include "material/material_json.h"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace lookbench {

// Writes `gltfPath` (a .gltf), its .bin and the textures (<stem>_<slot>.<ext>) into its folder.
// Refuses missing textures, naming the slot. Returns "" or "<path>: <reason>".
std::string exportMaterialGltf(const MaterialDocument& document, const std::filesystem::path& gltfPath);

// Writes `glbPath`, one binary glTF file holding the sphere and every texture. Returns "" or
// "<path>: <reason>"; the file is written atomically.
std::string exportMaterialGlb(const MaterialDocument& document, const std::filesystem::path& glbPath);

// The names of the materials of a .gltf/.glb ("" for unnamed ones), or nullopt with *error set.
std::optional<std::vector<std::string>> gltfMaterialNames(const std::filesystem::path& path, std::string* error);

// Material `materialIndex` of `path` as a new document (sourcePath empty: save it where you want).
// Texture paths point at the glTF's own image files; embedded images and merged ORM maps are written
// into `extractFolder` (default: <gltf folder>/<stem>_textures). Errors: "<path>: <reason>".
std::optional<MaterialDocument> importGltfMaterial(const std::filesystem::path& path, int materialIndex,
                                                   std::string* error,
                                                   const std::filesystem::path& extractFolder = {});

// importGltfMaterial() then exportMaterialFolder(): material `materialIndex` of `gltfPath` becomes a
// self-contained preset folder (material.json + textures/). Returns "" or "<path>: <reason>".
std::string importGltfMaterialAsPreset(const std::filesystem::path& gltfPath, int materialIndex,
                                       const std::filesystem::path& presetFolder);

} // namespace lookbench
