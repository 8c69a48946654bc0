#pragma once
// The material as a MaterialX 1.39 document, for Houdini, Maya, Blender or a USD pipeline: an
// open_pbr_surface node wired to a surfacematerial, an image node per texture (colour maps in
// srgb_texture or lin_rec709, data maps raw), the ORM map split by extract nodes, the normal map through
// a normalmap node, the UV tiling and offset as one texcoord transform every image reads. Values come
// from the parameter table's MaterialX column (material_parameters.h). What OpenPBR has no input for
// (parallax, ambient and specular occlusion, the height map) is kept as lookbench_* attributes on the
// surfacematerial and listed in the notes. docs/exchange.md lists the whole mapping.

#include "material/material_json.h"

#include <array>
#include <filesystem>
#include <string>
#include <vector>

namespace lookbench {

// Writes `mtlxPath` and copies the textures beside it (<stem>_<slot>.<ext>, named by relative file
// names), every file atomically. Refuses missing textures, naming the slot. Returns "" or
// "<path>: <reason>". *notes (when given) receives one line per thing MaterialX has no input for.
std::string exportMaterialX(const MaterialDocument& document, const std::filesystem::path& mtlxPath,
                            std::vector<std::string>* notes = nullptr);

// The document's text alone, with texture file names `textureFiles` (by slot; "" for none), and the
// notes. The export writes exactly this.
std::string materialXDocument(const Material& material, const std::array<std::string, kTextureSlotCount>& textureFiles,
                              std::vector<std::string>* notes);

// A valid MaterialX element name from any text: letters, digits and '_' kept, anything else '_', and a
// leading digit (or nothing) prefixed with "M_".
std::string materialXName(const std::string& text);

} // namespace lookbench
