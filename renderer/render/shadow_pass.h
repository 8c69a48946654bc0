#pragma once
// The point light's shadow map (issue 22): the casters' depth from the light (render/shadow_frustum.h
// decides the frustum), with slope-scaled polygon offset, and its bindings for the PBR programs that
// read it (USE_POINT_SHADOWS, shaders/pbr/shadows.glsl): the PointShadow UBO at binding 5, the map
// on kUnitShadowCompare (bilinear PCF) and kUnitShadowDepth (raw depth, PCSS blocker search).
// Only frames whose key has USE_POINT_SHADOWS run it: shadows off cost nothing.

#include "gl/gl_objects.h"
#include "gl/shader_library.h"
#include "render/gpu_uniforms.h"
#include "render/shadow_depth_variant.h"
#include "render/shadow_frustum.h"

#include <functional>

namespace lookbench::render {

constexpr unsigned kShadowUniformBinding = 5;

// Storage for a size x size depth map, its depth-only framebuffer, and its two samplers: `compare`
// (bilinear PCF, depth compare) and `raw` (nearest, for a PCSS blocker search), both lit outside.
void allocateShadowDepthMap(int size, GLuint depth, GLuint framebuffer, GLuint compare, GLuint raw);

class ShadowPass {
public:
    // Texels per side: fine enough for a sharp edge under a small light at the preview's scale.
    static constexpr int kMapSize = 1024;

    explicit ShadowPass(ShaderLibrary& shaders);

    // Renders the depth of what `drawCasters` draws (it binds each object's uniforms and draws its
    // mesh with the depth program of its variant, from the function it is given: render/shadow_depth_variant.h)
    // and uploads the uniforms. An invalid frustum clears nothing
    // and marks the map off in the uniforms. Leaves depth test on, culling and polygon offset off.
    // Returns the draw calls issued.
    int render(const ShadowFrustum& frustum, float lightRadius,
               const std::function<int(const ShadowDepthProgramFor&)>& drawCasters);
    void bind() const;

private:
    ShaderLibrary& m_shaders;
    gl::Texture m_depth;
    gl::Framebuffer m_framebuffer;
    gl::Sampler m_compare, m_raw;
    gl::Buffer m_uniforms;
};

} // namespace lookbench::render
