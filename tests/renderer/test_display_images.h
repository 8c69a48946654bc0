#pragma once
// HDR test images of the display-pass tests (test_display_pass.cpp, test_ocio.cpp), as GL textures.

#include "gl/gl_objects.h"

#include <glm/glm.hpp>

#include <cmath>
#include <limits>
#include <vector>

namespace lookbench::test {

// The tonemap test image, rows counted from the bottom (GL's texel (0, 0)), `width` texels wide:
// row 0 grey, rows 1-3 coloured ramps, each from 1e-4 to 1e4 in log steps across the width; row 4 holds
// the bad texels (NaN, +-Inf, negatives, 1e30, mixes), repeated to fill the row.
struct RampImage {
    int width = 0, height = 5;
    std::vector<glm::vec4> texels;
    glm::vec3 at(int x, int y) const { return glm::vec3(texels[size_t(y) * size_t(width) + size_t(x)]); }
};

inline RampImage makeRampImage(int width)
{
    const float inf = std::numeric_limits<float>::infinity();
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const glm::vec3 tints[] = {{1.0f, 1.0f, 1.0f}, {1.0f, 0.5f, 0.1f}, {0.1f, 1.0f, 0.3f}, {0.2f, 0.05f, 1.0f}};
    const glm::vec3 bad[] = {{nan, nan, nan}, {inf, inf, inf},   {-inf, -inf, -inf}, {-1.0f, 0.5f, 2.0f},
                             {1e30f, 1e30f, 1e30f}, {nan, 1.0f, inf}, {1e30f, 0.0f, -1e30f}, {0.0f, 0.0f, 0.0f}};
    RampImage image;
    image.width = width;
    image.texels.resize(size_t(width) * size_t(image.height));
    for (int x = 0; x < width; ++x) {
        const float v = std::pow(10.0f, -4.0f + 8.0f * float(x) / float(width - 1));
        for (int row = 0; row < 4; ++row)
            image.texels[size_t(row) * size_t(width) + size_t(x)] = glm::vec4(v * tints[row], 1.0f);
        image.texels[size_t(4) * size_t(width) + size_t(x)] = glm::vec4(bad[x % 8], 1.0f);
    }
    return image;
}

inline gl::Texture uploadRgba32f(int width, int height, const glm::vec4* texels)
{
    gl::Texture t = gl::createTexture(GL_TEXTURE_2D);
    glTextureStorage2D(t.id(), 1, GL_RGBA32F, width, height);
    glTextureSubImage2D(t.id(), 0, 0, 0, width, height, GL_RGBA, GL_FLOAT, texels);
    return t;
}

} // namespace lookbench::test
