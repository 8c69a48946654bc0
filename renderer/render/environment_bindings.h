#pragma once
// The IBL textures every scene pass reads, on their fixed units (render/gpu_uniforms.h): the baked
// environment's irradiance, prefiltered and source cubes and the BRDF LUT, or a black cube in place
// of each cube when there is no valid environment.

#include "gl/gl_objects.h"
#include "ibl/brdf_lut.h"
#include "ibl/environment_maps.h"
#include "ibl/sheen_lut.h"

namespace lookbench::render {

class EnvironmentBindings {
public:
    EnvironmentBindings();
    void bind(const EnvironmentMaps* environment) const;

private:
    BrdfLut m_brdfLut;
    SheenLut m_sheenLut; // the sheen lobe's albedo table (MATERIAL_SHEEN)
    gl::Texture m_blackCube;
};

} // namespace lookbench::render
