#include "ibl/brdf_lut.h"

namespace lookbench {
namespace embedded {
extern const int kBrdfLutTableSize;
extern const float kBrdfLutTable[];
} // namespace embedded

const std::vector<float>& BrdfLut::table(int* size)
{
    static const std::vector<float> data(embedded::kBrdfLutTable,
                                         embedded::kBrdfLutTable + size_t(embedded::kBrdfLutTableSize) *
                                                                       embedded::kBrdfLutTableSize * 2);
    if (size)
        *size = embedded::kBrdfLutTableSize;
    return data;
}

BrdfLut::BrdfLut() : m_texture(gl::createTexture(GL_TEXTURE_2D))
{
    const std::vector<float>& data = table(&m_size);
    glTextureStorage2D(m_texture.id(), 1, GL_RG32F, m_size, m_size);
    glTextureSubImage2D(m_texture.id(), 0, 0, 0, m_size, m_size, GL_RG, GL_FLOAT, data.data());
    glTextureParameteri(m_texture.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTextureParameteri(m_texture.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTextureParameteri(m_texture.id(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTextureParameteri(m_texture.id(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
}

} // namespace lookbench
