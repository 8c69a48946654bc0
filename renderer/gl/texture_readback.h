#pragma once
// Level 0 of a 2D colour texture read back as RGB floats with rows from the TOP, as image files
// store them (GL's row 0 is the bottom).

#include <epoxy/gl.h>

#include <vector>

namespace lookbench::gl {

std::vector<float> readRgbRowsFromTop(GLuint texture, int width, int height);

} // namespace lookbench::gl
