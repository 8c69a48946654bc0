#pragma once
// The point light's shadow map (issue 22): the casters' depth from the light (render/shadow_frustum.h
// decides the frustum), with slope-scaled polygon offset, and its bindings for the PBR programs that
// read it (USE_POINT_SHADOWS, shaders/pbr/shadows.glsl): the PointShadow UBO at binding 5, the map
// on texture units 11 (compare sampler, bilinear PCF) and 10 (raw depth, PCSS blocker search).
// Only frames whose key has USE_POINT_SHADOWS run it: shadows off cost nothing.

#include "gl/gl_objects.h"
#include "gl/shader_library.h"
#include "render/shadow_frustum.h"

#include <functional>

namespace lookbench::render {

constexpr unsigned kShadowUniformBinding = 5;
constexpr unsigned kUnitShadowCompare = 11;
constexpr unsigned kUnitShadowDepth = 10; // not 12: the clearcoat normal map's unit (gpu_uniforms.h)

class ShadowPass {
public:
    // Texels per side: 1024 keeps a 1 m sphere's shadow edge at ~2 mm per texel at 3 m.
    static constexpr int kMapSize = 1024;

    explicit ShadowPass(ShaderLibrary& shaders);

    // Renders the depth of what `drawCasters` draws (it binds each object's uniforms and draws its
    // mesh; the depth program is bound) and uploads the uniforms. An invalid frustum clears nothing
    // and marks the map off in the uniforms. Leaves depth test on, culling and polygon offset off.
    // Returns the draw calls issued.
    int render(const ShadowFrustum& frustum, float lightRadius, const std::function<int()>& drawCasters);
    void bind() const;

private:
    ShaderLibrary& m_shaders;
    gl::Texture m_depth;
    gl::Framebuffer m_framebuffer;
    gl::Sampler m_compare, m_raw;
    gl::Buffer m_uniforms;
};

} // namespace lookbench::render
