#pragma once
// The material's parameters, each declared once: JSON key, kind, valid range, the editor's range and
// precision, label, the Material field it lives in (whose initialiser is its default) and where glTF
// and MaterialX keep it. The JSON reader and writer, the Material panel's rows, the schema test and the glTF
// import and export are driven by this table, so a new scalar or colour parameter is one line here
// plus its shading. The MaterialX export (material/materialx_export.h) reads the MaterialX column. Name, normal
// convention and the texture slots have shapes of their own and are handled beside it.

#include "material/material.h"

#include <span>
#include <string_view>

namespace lookbench {

enum class ParameterKind { Number, Integer, Boolean, Colour, Vec2 };

// Where glTF keeps a parameter, as plain data: this library knows nothing of tinygltf, gltf/ reads it.
enum class GltfPlace {
    None,      // no word on the glTF material: left out, or carried elsewhere (UV tiling: the textures)
    Core,      // a core material property: `where` is its path, "pbrMetallicRoughness.metallicFactor"
    Extension, // member `key` of the material extension named `where`: KHR_materials_ior / ior
    Extras,    // extras.lookbench.<JSON key>: our own export's, read back by our import alone
};

enum class GltfConversion {
    None,
    RgbOfRgba, // a colour kept as the RGB of an RGBA factor: export writes alpha 1, alpha is not read into it
    ZeroIsMax, // 0 means infinite (KHR_materials_ior): import takes the parameter's max, without a note
};

struct GltfMapping {
    GltfPlace place = GltfPlace::None;
    const char* where = ""; // Core: the property's path in the material object; Extension: its name
    const char* key = "";   // Extension: the member holding the value
    // Core and Extension: what an absent value means (for each component of a colour). Import falls
    // back to it; export leaves it out, and an extension holding nothing else is not written.
    double absent = 0.0;
    GltfConversion conversion = GltfConversion::None;
};

// Where MaterialX keeps a parameter, as plain data: material/materialx_export.cpp writes it.
enum class MaterialXPlace {
    Unset,       // no row keeps this (the table's test checks): a new parameter says where it goes
    Surface,     // input `input` of the open_pbr_surface node (times its texture, where one is bound)
    NodeInput,   // input `input` of the node the export makes for a texture (`node`: "normalmap")
    UvTransform, // the texture coordinate transform every image node reads
    Attribute,   // no MaterialX input: custom attribute lookbench_<JSON key> on the surfacematerial, noted
    Custom,      // written by code of its own in materialx_export.cpp: geometry_opacity with the alpha mode,
                 // transmission_color and transmission_depth from the volume (docs/lobe-volume.md)
    Anisotropy,  // converted to OpenPBR's specular_roughness_anisotropy and geometry_tangent (docs/lobe-anisotropy.md)
};

struct MaterialXMapping {
    MaterialXPlace place = MaterialXPlace::Unset;
    const char* input = ""; // Surface, NodeInput: the input's name ("base_color", "scale")
    const char* node = "";  // NodeInput: the node's category ("normalmap")
};

// The layer a parameter belongs to: Base rows are the Material panel's factors; the others are shown
// in that lobe's own section (app/editor/panels/material_lobe_sections.h, docs/lobe-*.md).
// Opacity and Volume (docs/opacity.md, docs/lobe-volume.md) have sections of their own too.
enum class MaterialLobe { Base, Clearcoat, Sheen, Specular, Opacity, Volume, Anisotropy, Iridescence };

struct MaterialParameter {
    const char* key;   // JSON key
    const char* label; // what the Material panel calls it ("" when the panel shows no row for it)
    ParameterKind kind;
    double min, max;     // valid range, checked on load (for every component)
    double uiMin, uiMax; // the panel's slider range (within [min, max])
    int decimals;        // the panel's precision
    // The field, by kind: exactly one is set.
    float Material::*number = nullptr;
    int Material::*integer = nullptr;
    bool Material::*boolean = nullptr;
    glm::vec3 Material::*colour = nullptr;
    glm::vec2 Material::*vec2 = nullptr;
    GltfMapping gltf{}; // where glTF keeps it
    MaterialXMapping mtlx{}; // where MaterialX keeps it
    MaterialLobe lobe = MaterialLobe::Base;
};

// Every parameter, in the order the Material panel shows them.
std::span<const MaterialParameter> materialParameters();

// Its default (the Material field's initialiser), component `component` of a colour or vec2; a
// boolean is 0 or 1. What a double-click on its control restores.
double parameterDefault(const MaterialParameter& parameter, int component = 0);

// The parameter with JSON key `key`, or nullptr.
const MaterialParameter* findMaterialParameter(std::string_view key);

} // namespace lookbench
