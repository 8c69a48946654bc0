#include "ibl/brdf_lut.h"

namespace lookbench {
namespace embedded {
extern const int kBrdfLutTableSize;
extern const float kBrdfLutTable[];
extern const float kSpecularDominantTable[];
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

const std::vector<float>& BrdfLut::dominantMixTable()
{
    static const std::vector<float> data(embedded::kSpecularDominantTable,
                                         embedded::kSpecularDominantTable +
                                             size_t(embedded::kBrdfLutTableSize) * embedded::kBrdfLutTableSize * 2);
    return data;
}

BrdfLut::BrdfLut() : m_texture(gl::createTexture(GL_TEXTURE_2D))
{
    const std::vector<float>& ab = table(&m_size);
    const std::vector<float>& mix = dominantMixTable();
    std::vector<float> data(size_t(m_size) * m_size * 4);
    for (size_t i = 0; i < size_t(m_size) * m_size; ++i) {
        data[i * 4] = ab[i * 2];
        data[i * 4 + 1] = ab[i * 2 + 1];
        data[i * 4 + 2] = mix[i * 2];
        data[i * 4 + 3] = mix[i * 2 + 1];
    }
    glTextureStorage2D(m_texture.id(), 1, GL_RGBA32F, m_size, m_size);
    glTextureSubImage2D(m_texture.id(), 0, 0, 0, m_size, m_size, GL_RGBA, GL_FLOAT, data.data());
    glTextureParameteri(m_texture.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTextureParameteri(m_texture.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTextureParameteri(m_texture.id(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTextureParameteri(m_texture.id(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
}

} // namespace lookbench
