#pragma once
// The material's parameters, each declared once: JSON key, kind, valid range, the editor's range and
// precision, label, and the Material field it lives in (whose initialiser is its default). The JSON
// reader and writer, the Material panel's rows and the schema test are driven by this table, so a
// new scalar or colour parameter is one line here plus its shading. Name, normal convention and the
// texture slots have shapes of their own and are handled beside it.

#include "material/material.h"

#include <span>
#include <string_view>

namespace lookbench {

enum class ParameterKind { Number, Integer, Boolean, Colour, Vec2 };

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
};

// Every parameter, in the order the Material panel shows them.
std::span<const MaterialParameter> materialParameters();

// The parameter with JSON key `key`, or nullptr.
const MaterialParameter* findMaterialParameter(std::string_view key);

} // namespace lookbench
