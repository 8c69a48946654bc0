#include "render/environment_bindings.h"

#include "render/gpu_uniforms.h"

#include <glm/glm.hpp>

namespace lookbench::render {

EnvironmentBindings::EnvironmentBindings() : m_blackCube(gl::createTexture(GL_TEXTURE_CUBE_MAP))
{
    const glm::vec4 black(0.0f);
    glTextureStorage2D(m_blackCube.id(), 1, GL_RGBA16F, 1, 1);
    glClearTexImage(m_blackCube.id(), 0, GL_RGBA, GL_FLOAT, &black[0]);
}

void EnvironmentBindings::bind(const EnvironmentMaps* environment) const
{
    const bool ibl = environment && environment->valid();
    glBindTextureUnit(kUnitIrradiance, ibl ? environment->irradiance.id() : m_blackCube.id());
    glBindTextureUnit(kUnitPrefiltered, ibl ? environment->prefiltered.id() : m_blackCube.id());
    glBindTextureUnit(kUnitEnvironment, ibl ? environment->environment.id() : m_blackCube.id());
    glBindTextureUnit(kUnitBrdfLut, m_brdfLut.texture());
    glBindTextureUnit(kUnitSheenLut, m_sheenLut.texture());
}

} // namespace lookbench::render
