#pragma once
// The split-sum BRDF LUT (Karis 2013): R = scale A, G = bias B, specular = prefiltered * (F0 A + B).
// GPU texture layout: s = NdotV, t = roughness, texel centres ((i + 0.5) / size). (Files written by
// `lookbench bake` flip rows so the top row is the roughest, per CONVENTIONS.md.)
// The table does not depend on the scene: it is computed once at build time by the CPU reference
// (renderer/math/brdf_lut_reference.h) and embedded; uploading it costs one glTextureSubImage2D.

#include "gl/gl_objects.h"

#include <vector>

namespace lookbench {

class BrdfLut {
public:
    // Uploads the embedded table into a GL_RG32F texture with linear filtering, clamped.
    BrdfLut();
    GLuint texture() const { return m_texture.id(); }
    int size() const { return m_size; }
    // The embedded table: size * size pairs (A, B), row t = roughness index.
    static const std::vector<float>& table(int* size);

private:
    gl::Texture m_texture;
    int m_size = 0;
};

} // namespace lookbench
