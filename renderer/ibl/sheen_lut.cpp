#include "ibl/sheen_lut.h"

#include "math/layered_brdf.h"

namespace lookbench {

const std::vector<float>& SheenLut::table(int* size)
{
    static const std::vector<float> data = brdf::computeSheenLut(brdf::kSheenLutSize, brdf::kSheenLutSteps);
    if (size)
        *size = brdf::kSheenLutSize;
    return data;
}

SheenLut::SheenLut() : m_texture(gl::createTexture(GL_TEXTURE_2D))
{
    const std::vector<float>& data = table(&m_size);
    glTextureStorage2D(m_texture.id(), 1, GL_R32F, m_size, m_size);
    glTextureSubImage2D(m_texture.id(), 0, 0, 0, m_size, m_size, GL_RED, GL_FLOAT, data.data());
    glTextureParameteri(m_texture.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTextureParameteri(m_texture.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTextureParameteri(m_texture.id(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTextureParameteri(m_texture.id(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
}

} // namespace lookbench
