#include "gl/texture_readback.h"

#include <algorithm>
#include <climits>
#include <cstddef>

namespace lookbench::gl {

std::vector<float> readRgbRowsFromTop(GLuint texture, int width, int height)
{
    if (width <= 0 || height <= 0 || !texture)
        return {};
    const std::size_t row = std::size_t(width) * 3;
    std::vector<float> out(row * std::size_t(height));
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    // In bands of rows whose byte count fits the GLsizei the call takes (a 16384^2 RGB float image
    // does not), each band's rows then flipped into place, top row first.
    const int bandRows = int(std::clamp<std::size_t>(std::size_t(INT_MAX) / (row * sizeof(float)), 1, std::size_t(height)));
    std::vector<float> band(row * std::size_t(bandRows));
    for (int y0 = 0; y0 < height; y0 += bandRows) {
        const int rows = std::min(bandRows, height - y0);
        glGetTextureSubImage(texture, 0, 0, y0, 0, width, rows, 1, GL_RGB, GL_FLOAT,
                             GLsizei(std::size_t(rows) * row * sizeof(float)), band.data());
        for (int r = 0; r < rows; ++r)
            std::copy_n(band.data() + std::size_t(r) * row, row, out.data() + std::size_t(height - 1 - (y0 + r)) * row);
    }
    return out;
}

} // namespace lookbench::gl
