#pragma once
// A scene-linear frame as the renderer and the editor read it back: RGB floats, rows from the top.

#include <glm/glm.hpp>

#include <cmath>
#include <cstddef>
#include <vector>

namespace lookbench::test {

struct HdrFrame {
    int width = 0, height = 0;
    std::vector<float> rgb;
    glm::vec3 at(int x, int y) const
    {
        const size_t i = (size_t(y) * size_t(width) + size_t(x)) * 3;
        return {rgb[i], rgb[i + 1], rgb[i + 2]};
    }
    glm::vec3 centre() const { return at(width / 2, height / 2); }
    bool allFinite() const
    {
        for (float v : rgb)
            if (!std::isfinite(v))
                return false;
        return true;
    }
};

// Rec. 709 luminance of a linear colour.
inline float luminance(const glm::vec3& c)
{
    return 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b;
}

} // namespace lookbench::test
