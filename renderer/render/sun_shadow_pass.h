#pragma once
// The sun's uniforms and shadow map on the GPU (issue 22): the SunLight UBO at binding 8 for every
// USE_SUN_LIGHT frame; for USE_SUN_SHADOWS frames also the casters' depth along the sun
// (render/sun_light.h decides the box), with slope-scaled polygon offset, on kUnitSunShadowCompare
// (bilinear PCF) and kUnitSunShadowDepth (raw depth, PCSS blocker search). The map is allocated by
// the first frame that needs it: without a split sun nothing of this exists.

#include "gl/gl_objects.h"
#include "gl/shader_library.h"
#include "ibl/environment_maps.h"
#include "render/shadow_depth_variant.h"
#include "render/sun_light.h"

#include <functional>

namespace lookbench::render {

class SunShadowPass {
public:
    // 1024 texels over the casters' bounding sphere: 2 mm per texel for a 1 m sphere.
    static constexpr int kMapSize = 1024;

    explicit SunShadowPass(ShaderLibrary& shaders);

    // Uploads the sun's uniforms; with `shadows` and a valid frustum, renders the depth of what
    // `drawCasters` draws (it binds each object's uniforms and draws its mesh with the depth program
    // of its variant, from the function it is given). Returns the draw calls issued. Leaves depth test on, culling and polygon offset off.
    int prepare(const SunLight& sun, const SceneDescription& scene, bool shadows, const SunShadowFrustum& frustum,
                const std::function<int(const ShadowDepthProgramFor&)>& drawCasters);
    void bind(bool shadows) const;
    static void unbind(bool shadows);

private:
    void ensureMap();
    ShaderLibrary& m_shaders;
    gl::Buffer m_uniforms;
    gl::Texture m_depth;
    gl::Framebuffer m_framebuffer;
    gl::Sampler m_compare, m_raw;
};

} // namespace lookbench::render
