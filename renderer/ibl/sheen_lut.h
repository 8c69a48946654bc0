#pragma once
// The sheen albedo table E(NdotV, sheen roughness) of the Charlie sheen (docs/lobe-sheen.md): how
// much a white sheen reflects in a white furnace, which the base below it loses (glTF's albedo
// scaling) and which the image-based sheen is weighted by. Independent of the scene, so it is
// computed once per process by the CPU reference (math/layered_brdf.h computeSheenLutTables: a 48^2
// midpoint quadrature per texel) and
// uploaded as GL_RG32F, s = NdotV, t = roughness, linear, clamped, as the BRDF LUT. Red: the raw E,
// above 1 at grazing for low roughness (the shaders use min(E, 1) and 1 / max(E, 1)); green: where
// its environment light is read, the sine of the lobe centroid's angle from N (math/sheen_dominant_direction.h).

#include "gl/gl_objects.h"
#include "math/layered_brdf.h"

#include <vector>

namespace lookbench {

class SheenLut {
public:
    SheenLut();
    GLuint texture() const { return m_texture.id(); }
    // The table (kSheenLutSize^2 values, row t = roughness index), computed on first use.
    static const std::vector<float>& table(int* size);
    // Both tables, computed together on first use (math/layered_brdf.h computeSheenLutTables).
    static const brdf::SheenLutTables& tables(int* size);

private:
    gl::Texture m_texture;
    int m_size = 0;
};

} // namespace lookbench
