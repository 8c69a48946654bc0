#include "math/cube_map.h"

#include <cmath>

namespace lookbench {

glm::dvec3 cubeFaceDirection(int face, double s, double t)
{
    const double sc = 2.0 * s - 1.0;
    const double tc = 2.0 * t - 1.0;
    switch (face) {
    case 0: return {1.0, -tc, -sc};
    case 1: return {-1.0, -tc, sc};
    case 2: return {sc, 1.0, tc};
    case 3: return {sc, -1.0, -tc};
    case 4: return {sc, -tc, 1.0};
    default: return {-sc, -tc, -1.0};
    }
}

glm::dvec3 cubeTexelDirection(int face, int x, int y, int size)
{
    return glm::normalize(cubeFaceDirection(face, (x + 0.5) / size, (y + 0.5) / size));
}

namespace {
// Integral of the solid angle over the face rectangle [0, x] x [0, y] (in [-1, 1] face units).
// GLSL twin: areaElement() in shaders/common/cube_map.glsl.
double areaElement(double x, double y)
{
    return std::atan2(x * y, std::sqrt(x * x + y * y + 1.0));
}
} // namespace

double cubeTexelSolidAngle(int x, int y, int size)
{
    const double inv = 1.0 / size;
    const double x0 = 2.0 * x * inv - 1.0, x1 = 2.0 * (x + 1) * inv - 1.0;
    const double y0 = 2.0 * y * inv - 1.0, y1 = 2.0 * (y + 1) * inv - 1.0;
    return areaElement(x0, y0) - areaElement(x0, y1) - areaElement(x1, y0) + areaElement(x1, y1);
}

void cubeFaceFromDirection(const glm::dvec3& d, int* face, double* s, double* t)
{
    const glm::dvec3 a = glm::abs(d);
    double sc, tc, ma;
    if (a.x >= a.y && a.x >= a.z) {
        ma = a.x;
        if (d.x > 0) { *face = 0; sc = -d.z; tc = -d.y; }
        else { *face = 1; sc = d.z; tc = -d.y; }
    } else if (a.y >= a.z) {
        ma = a.y;
        if (d.y > 0) { *face = 2; sc = d.x; tc = d.z; }
        else { *face = 3; sc = d.x; tc = -d.z; }
    } else {
        ma = a.z;
        if (d.z > 0) { *face = 4; sc = d.x; tc = -d.y; }
        else { *face = 5; sc = -d.x; tc = -d.y; }
    }
    *s = 0.5 * (sc / ma + 1.0);
    *t = 0.5 * (tc / ma + 1.0);
}

} // namespace lookbench
