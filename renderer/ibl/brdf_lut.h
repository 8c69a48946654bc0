#pragma once
// The split-sum BRDF LUT (Karis 2013): R = scale A, G = bias B, specular = prefiltered * (F0 A + B);
// channels b and a hold the dominant-direction mixes tA and tB (math/specular_dominant_direction.h).
// GPU texture layout: s = NdotV, t = roughness, texel centres ((i + 0.5) / size). (Files written by
// `lookbench bake` flip rows so the top row is the roughest, per CONVENTIONS.md.)
// The tables do not depend on the scene: they are computed once at build time by the CPU references
// (renderer/math/brdf_lut_reference.h, specular_dominant_direction.h) and embedded; uploading them
// costs one glTextureSubImage2D. Files written by `lookbench bake` hold (A, B, 0) (CONVENTIONS.md).

#include "gl/gl_objects.h"

#include <vector>

namespace lookbench {

class BrdfLut {
public:
    // Uploads the embedded tables into a GL_RGBA32F texture (A, B, tA, tB) with linear filtering, clamped.
    BrdfLut();
    GLuint texture() const { return m_texture.id(); }
    int size() const { return m_size; }
    // The embedded table: size * size pairs (A, B), row t = roughness index.
    static const std::vector<float>& table(int* size);
    // The embedded dominant-direction mixes: size * size pairs (tA, tB), same rows and columns as table().
    static const std::vector<float>& dominantMixTable();

private:
    gl::Texture m_texture;
    int m_size = 0;
};

} // namespace lookbench
