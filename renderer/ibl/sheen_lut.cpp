#include "ibl/sheen_lut.h"

#include "math/layered_brdf.h"

namespace lookbench {

const brdf::SheenLutTables& SheenLut::tables(int* size)
{
    static const brdf::SheenLutTables data = brdf::computeSheenLutTables(brdf::kSheenLutSize, brdf::kSheenLutSteps);
    if (size)
        *size = brdf::kSheenLutSize;
    return data;
}

const std::vector<float>& SheenLut::table(int* size)
{
    return tables(size).albedo;
}

SheenLut::SheenLut() : m_texture(gl::createTexture(GL_TEXTURE_2D))
{
    const brdf::SheenLutTables& t = tables(&m_size);
    const std::vector<float>& albedo = t.albedo;
    const std::vector<float>& direction = t.directionSine;
    std::vector<float> texels(albedo.size() * 2);
    for (size_t i = 0; i < albedo.size(); ++i) {
        texels[2 * i] = albedo[i];
        texels[2 * i + 1] = direction[i];
    }
    glTextureStorage2D(m_texture.id(), 1, GL_RG32F, m_size, m_size);
    glTextureSubImage2D(m_texture.id(), 0, 0, 0, m_size, m_size, GL_RG, GL_FLOAT, texels.data());
    glTextureParameteri(m_texture.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTextureParameteri(m_texture.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTextureParameteri(m_texture.id(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTextureParameteri(m_texture.id(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
}

} // namespace lookbench
