#include "gl/texture_readback.h"

#include <cstddef>
#include <cstring>

namespace lookbench::gl {

std::vector<float> readRgbRowsFromTop(GLuint texture, int width, int height)
{
    if (width <= 0 || height <= 0 || !texture)
        return {};
    std::vector<float> bottomUp(std::size_t(width) * std::size_t(height) * 3);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glGetTextureImage(texture, 0, GL_RGB, GL_FLOAT, GLsizei(bottomUp.size() * sizeof(float)), bottomUp.data());
    std::vector<float> out(bottomUp.size());
    const std::size_t row = std::size_t(width) * 3;
    for (int y = 0; y < height; ++y)
        std::memcpy(out.data() + std::size_t(y) * row, bottomUp.data() + std::size_t(height - 1 - y) * row,
                    row * sizeof(float));
    return out;
}

} // namespace lookbench::gl
