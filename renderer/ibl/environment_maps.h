#pragma once
// The GPU-side result of baking one HDRI, everything shading and the skybox need.
// Layout (CONVENTIONS.md): the environment and prefiltered maps are cube maps in GL's cube
// orientation, sampled with world directions; roughness of prefilter mip m is m / (levels - 1).

#include "gl/gl_objects.h"
#include "math/sun_detection.h"

#include <glm/glm.hpp>

#include <array>
#include <string>

namespace lookbench {

struct EnvironmentMaps {
    gl::Texture environment; // GL_TEXTURE_CUBE_MAP, RGBA16F, full mip chain (skybox, filtered sampling source)
    gl::Texture prefiltered; // GL_TEXTURE_CUBE_MAP, RGBA16F, mip m holds roughness m / (prefilterLevels - 1)
    gl::Texture irradiance;  // GL_TEXTURE_CUBE_MAP, RGBA16F, E(n) / pi
    std::array<glm::vec3, 9> irradianceSH{}; // E(n)/pi as SH9 (order 0..2), same convention as math/sh9.h
    int environmentSize = 0;  // face edge of mip 0
    int prefilterSize = 0;    // face edge of prefilter mip 0
    int prefilterLevels = 0;
    int irradianceSize = 0;
    std::string sourceName;   // the HDRI's file name, for labels
    // Issue 22, BakeSettings::splitSun: the sun split off the HDRI (present only then). Irradiance and
    // prefilter were baked from `bakeSource` (the HDRI less its disc); `environment` keeps the whole
    // HDRI for the sky and the reference, so the sun is drawn as a directional light
    // (shaders/pbr/sun_light.glsl) by real-time frames only.
    SunLight sun;
    gl::Texture bakeSource;   // the sunless environment cube the maps were baked from (split only)
    int bakeSourceSize = 0;   // its face edge (half the environment's, at least the prefilter's)
    std::string sunDescription; // describeSun() of the bake's detection ("" when the split was not asked)
    bool valid() const { return bool(environment); }
};

} // namespace lookbench
