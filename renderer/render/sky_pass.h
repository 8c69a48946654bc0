#pragma once
// The background behind the scene's surfaces, in the two ways a frame can show it:
// - 1-sample frames draw the skybox where nothing drew (depth LEQUAL, at z = w), from the
//   environment's face array when it has one (render/sky_faces.h), without the depth test outside the
//   coverage rectangle;
// - multisampled frames composite it in the resolve (scene/sky_resolve.frag.glsl): the samples are
//   averaged and the sky is added behind their coverage, one lookup per pixel, and outside the
//   coverage rectangle the sky is drawn alone.
// For each program kind the three background modes are built together, so switching the mode in the
// editor compiles nothing.

#include "gl/gl_objects.h"
#include "ibl/environment_maps.h"
#include "render/coverage_split.h"
#include "render/gpu_mesh.h"
#include "render/program_cache.h"
#include "render/sky_faces.h"

#include <optional>

namespace lookbench::render {

struct SkyFrame {
    const EnvironmentMaps* environment = nullptr; // nullptr or invalid: no IBL (black or solid colour)
    BackgroundMode background = BackgroundMode::Environment;
    std::optional<Tonemapper> directDisplay; // the pass writes display-encoded colour
    CoverageSplit split;
};

class SkyPass {
public:
    explicit SkyPass(ProgramCache& programs);

    // A new environment was set: its faces are made on next use.
    void invalidate() { m_faces.invalidate(); }
    // Into the bound framebuffer, with the frame UBO and environment bound; depth writes are off.
    void drawSkybox(const SkyFrame& frame);
    // Resolves `samples` (a GL_TEXTURE_2D_MULTISAMPLE of `samples` samples) into `framebuffer`
    // (width x height) with the sky composited, the frame UBO and environment bound.
    void resolve(const SkyFrame& frame, GLuint framebuffer, int width, int height, GLuint samples, int sampleCount);

private:
    GLuint program(const SkyFrame& frame, ProgramPass pass, int sampleCount = 0);

    ProgramCache& m_programs;
    SkyFaces m_faces;
    GpuMesh m_cube;
    gl::VertexArray m_emptyVao = gl::createVertexArray(); // full-screen triangle and face-array cube
    // The sky reads mip 0 only: a sampler without mipmapping spares llvmpipe the per-pixel LOD and
    // two-level filter code of the cube's own LINEAR_MIPMAP_LINEAR state (same texels).
    gl::Sampler m_sampler = gl::createSampler();
};

} // namespace lookbench::render
