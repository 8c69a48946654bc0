#include "ibl/sheen_lut.h"

#include "math/layered_brdf.h"
#include "math/sheen_dominant_direction.h"

namespace lookbench {

const std::vector<float>& SheenLut::table(int* size)
{
    static const std::vector<float> data = brdf::computeSheenLut(brdf::kSheenLutSize, brdf::kSheenLutSteps);
    if (size)
        *size = brdf::kSheenLutSize;
    return data;
}

const std::vector<float>& SheenLut::directionTable(int* size)
{
    static const std::vector<float> data = brdf::computeSheenDominantTable(brdf::kSheenLutSize, brdf::kSheenLutSteps);
    if (size)
        *size = brdf::kSheenLutSize;
    return data;
}

SheenLut::SheenLut() : m_texture(gl::createTexture(GL_TEXTURE_2D))
{
    const std::vector<float>& albedo = table(&m_size);
    const std::vector<float>& direction = directionTable(nullptr);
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
