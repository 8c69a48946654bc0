#include "scene/screen_bounds.h"

#include <algorithm>
#include <cmath>

namespace lookbench {

namespace {

// An upper bound on how far the linear map `m` stretches a vector (its largest singular value): the
// square root of the largest absolute row sum of m^T m (Gershgorin's bound on its largest
// eigenvalue). Exact for rotations times a uniform scale; larger, so still safe, under shear.
double stretchBound(const glm::mat3& m)
{
    const glm::mat3 g = glm::transpose(m) * m;
    double rowSum = 0.0;
    for (int r = 0; r < 3; ++r)
        rowSum = std::max(rowSum, double(std::abs(g[0][r])) + std::abs(g[1][r]) + std::abs(g[2][r]));
    return std::sqrt(rowSum);
}

// The interval of projected slopes (lateral / depth) of a circle of radius r about (lateral p,
// depth q) seen from the origin, q > r: the two tangent lines through the eye. With
// t = sqrt(p^2 + q^2 - r^2), they are tan(theta -+ alpha) = (p t -+ r q) / (q t +- p r), where
// tan(theta) = p / q and sin(alpha) = r / |(p, q)|; both denominators are positive when q > r.
void tangentSlopes(double p, double q, double r, double& low, double& high)
{
    const double t = std::sqrt(p * p + q * q - r * r);
    low = (p * t - r * q) / (q * t + p * r);
    high = (p * t + r * q) / (q * t - p * r);
}

bool finite(const glm::vec4& v)
{
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z) && std::isfinite(v.w);
}

} // namespace

std::array<PixelRect, 4> bandsAround(const PixelRect& outer, const PixelRect& inner)
{
    if (inner.empty())
        return {outer, PixelRect{}, PixelRect{}, PixelRect{}};
    return {PixelRect{outer.x0, outer.y0, outer.x1, inner.y0}, PixelRect{outer.x0, inner.y1, outer.x1, outer.y1},
            PixelRect{outer.x0, inner.y0, inner.x0, inner.y1}, PixelRect{inner.x1, inner.y0, outer.x1, inner.y1}};
}

ScreenCoverage::ScreenCoverage(const glm::mat4& view, const glm::mat4& projection, int width, int height)
    : m_view(view), m_projection(projection), m_width(std::max(width, 0)), m_height(std::max(height, 0))
{
}

bool ScreenCoverage::boxNdc(const glm::mat4& world, const glm::vec3& boxMin, const glm::vec3& boxMax,
                            glm::vec4& ndc) const
{
    const glm::mat4 clipFromLocal = m_projection * m_view * world;
    ndc = glm::vec4(INFINITY, INFINITY, -INFINITY, -INFINITY);
    for (int c = 0; c < 8; ++c) {
        const glm::vec3 corner((c & 1) ? boxMax.x : boxMin.x, (c & 2) ? boxMax.y : boxMin.y,
                               (c & 4) ? boxMax.z : boxMin.z);
        const glm::vec4 p = clipFromLocal * glm::vec4(corner, 1.0f);
        // The box is convex, so with every corner in front of the eye all of it is, and its image is
        // inside the corners' bounding rectangle. A corner at or behind the eye breaks that.
        if (!finite(p) || !(p.w > 0.0f))
            return false;
        const glm::vec2 q = glm::vec2(p) / p.w;
        ndc = glm::vec4(glm::min(glm::vec2(ndc), q), glm::max(glm::vec2(ndc.z, ndc.w), q));
    }
    return finite(ndc);
}

bool ScreenCoverage::sphereNdc(const glm::mat4& world, const glm::vec3& centre, float radius, glm::vec4& ndc) const
{
    const glm::mat4& P = m_projection;
    // A perspective projection whose w is the view depth and whose x (y) depends on view x (y) and
    // depth only, as glm::perspective and off-centre frusta give; anything else keeps the box bound.
    if (P[0][3] != 0.0f || P[1][3] != 0.0f || P[2][3] != -1.0f || P[3][3] != 0.0f || P[1][0] != 0.0f ||
        P[3][0] != 0.0f || P[0][1] != 0.0f || P[3][1] != 0.0f)
        return false;
    const glm::mat4 viewFromLocal = m_view * world;
    const glm::vec4 c = viewFromLocal * glm::vec4(centre, 1.0f);
    const double r = double(radius) * stretchBound(glm::mat3(viewFromLocal));
    const double depth = -double(c.z);
    if (!finite(c) || !std::isfinite(r) || !(r >= 0.0) || !(depth > r))
        return false;
    double lowX, highX, lowY, highY;
    tangentSlopes(c.x, depth, r, lowX, highX);
    tangentSlopes(c.y, depth, r, lowY, highY);
    // ndc = P[0][0] x / depth - P[2][0] (clip w = depth, clip x = P[0][0] x - P[2][0] depth).
    const double x0 = P[0][0] * lowX - P[2][0], x1 = P[0][0] * highX - P[2][0];
    const double y0 = P[1][1] * lowY - P[2][1], y1 = P[1][1] * highY - P[2][1];
    ndc = glm::vec4(float(std::min(x0, x1)), float(std::min(y0, y1)), float(std::max(x0, x1)),
                    float(std::max(y0, y1)));
    return finite(ndc);
}

void ScreenCoverage::add(const glm::mat4& world, const glm::vec3& boxMin, const glm::vec3& boxMax,
                         const glm::vec3& centre, float radius)
{
    glm::vec4 box, sphere;
    const bool hasBox = boxNdc(world, boxMin, boxMax, box);
    const bool hasSphere = sphereNdc(world, centre, radius, sphere);
    if (!hasBox && !hasSphere) {
        m_rect = viewport();
        return;
    }
    glm::vec4 ndc = hasBox ? box : sphere;
    if (hasBox && hasSphere)
        ndc = glm::vec4(glm::max(glm::vec2(box), glm::vec2(sphere)),
                        glm::min(glm::vec2(box.z, box.w), glm::vec2(sphere.z, sphere.w)));
    // To pixels, rounded outwards with a pixel to spare for the rasteriser's fixed-point snapping
    // and the GPU's own rounding of the same transform. Clamping to just beyond [-1, 1] first keeps
    // the conversion in range; the viewport clamps the rest.
    const auto toPixel = [](float v, int size, bool upper) {
        const double w = (std::clamp(double(v), -2.0, 2.0) * 0.5 + 0.5) * size;
        return upper ? int(std::ceil(w)) + 1 : int(std::floor(w)) - 1;
    };
    PixelRect r{toPixel(ndc.x, m_width, false), toPixel(ndc.y, m_height, false), toPixel(ndc.z, m_width, true),
                toPixel(ndc.w, m_height, true)};
    r = {std::max(r.x0, 0), std::max(r.y0, 0), std::min(r.x1, m_width), std::min(r.y1, m_height)};
    if (r.empty())
        return;
    m_rect = m_rect.empty() ? r
                            : PixelRect{std::min(m_rect.x0, r.x0), std::min(m_rect.y0, r.y0),
                                        std::max(m_rect.x1, r.x1), std::max(m_rect.y1, r.y1)};
}

} // namespace lookbench
