#include "math/ibl_reference.h"

#include "math/brdf.h"
#include "math/constants.h"
#include "math/lat_long.h"

#include <algorithm>
#include <cmath>

namespace lookbench {

glm::dvec3 sampleLatLongBilinear(const HdrImage& image, const glm::dvec3& d)
{
    const glm::dvec2 uv = latLongFromDirection(d);
    const double fx = uv.x * image.width - 0.5;
    const double fy = std::clamp(uv.y * image.height - 0.5, 0.0, double(image.height - 1));
    const int x0 = int(std::floor(fx));
    const int y0 = int(std::floor(fy));
    const double tx = fx - x0, ty = fy - y0;
    auto px = [&](int x, int y) {
        x = ((x % image.width) + image.width) % image.width;
        y = std::clamp(y, 0, image.height - 1);
        return glm::dvec3(image.at(x, y));
    };
    return glm::mix(glm::mix(px(x0, y0), px(x0 + 1, y0), tx), glm::mix(px(x0, y0 + 1), px(x0 + 1, y0 + 1), tx), ty);
}

HdrImage downsampleLatLong(const HdrImage& image)
{
    HdrImage out;
    out.width = std::max(1, image.width / 2);
    out.height = std::max(1, image.height / 2);
    out.pixels.resize(size_t(out.width) * out.height);
    for (int y = 0; y < out.height; ++y) {
        const int ya = std::min(2 * y, image.height - 1), yb = std::min(2 * y + 1, image.height - 1);
        const double wa = latLongPixelSolidAngle(ya, image.width, image.height);
        const double wb = ya == yb ? 0.0 : latLongPixelSolidAngle(yb, image.width, image.height);
        for (int x = 0; x < out.width; ++x) {
            const int xa = std::min(2 * x, image.width - 1), xb = std::min(2 * x + 1, image.width - 1);
            const double wx = xa == xb ? 1.0 : 2.0;
            glm::dvec3 sum = wa * (glm::dvec3(image.at(xa, ya)) + (xa == xb ? glm::dvec3(0) : glm::dvec3(image.at(xb, ya))));
            if (wb > 0)
                sum += wb * (glm::dvec3(image.at(xa, yb)) + (xa == xb ? glm::dvec3(0) : glm::dvec3(image.at(xb, yb))));
            out.at(x, y) = glm::vec3(sum / ((wa + wb) * wx));
        }
    }
    return out;
}

std::vector<HdrImage> latLongPyramid(const HdrImage& image)
{
    std::vector<HdrImage> levels{image};
    while (levels.back().width > 8 && levels.back().height > 4)
        levels.push_back(downsampleLatLong(levels.back()));
    return levels;
}

glm::dvec3 irradianceReference(const HdrImage& image, const glm::dvec3& n)
{
    glm::dvec3 sum(0.0);
    for (int y = 0; y < image.height; ++y) {
        const double dw = latLongPixelSolidAngle(y, image.width, image.height);
        for (int x = 0; x < image.width; ++x) {
            const double c = glm::dot(n, latLongPixelDirection(x, y, image.width, image.height));
            if (c > 0.0)
                sum += glm::dvec3(image.at(x, y)) * (c * dw);
        }
    }
    return sum * kInvPi;
}

Sh9 projectLatLongSh9(const HdrImage& image)
{
    Sh9 sh{};
    for (int y = 0; y < image.height; ++y) {
        const double dw = latLongPixelSolidAngle(y, image.width, image.height);
        for (int x = 0; x < image.width; ++x) {
            const auto basis = sh9Basis(latLongPixelDirection(x, y, image.width, image.height));
            const glm::dvec3 L(image.at(x, y));
            for (int i = 0; i < 9; ++i)
                sh[i] += L * (basis[i] * dw);
        }
    }
    return sh;
}

namespace {
// Angle from R beyond which D(h) < 1e-4 D(0): tan(theta_h) = alpha sqrt(1e2 - 1) ~ 10 alpha, and
// theta_l = 2 theta_h for N = V = R.
double lobeCutoffAngle(double alpha)
{
    return std::min(kPi / 2.0, 2.0 * std::atan(10.0 * alpha));
}
} // namespace

glm::dvec3 prefilterReference(const std::vector<HdrImage>& pyramid, const glm::dvec3& R, double roughness)
{
    if (roughness <= 0.0)
        return sampleLatLongBilinear(pyramid.front(), R);
    const double alpha = roughness * roughness;
    const double cutoff = lobeCutoffAngle(alpha);
    // The lobe's width is about alpha radians in h, 2 alpha in l: take the coarsest level whose pixel
    // (pi / height radians) is at most a tenth of that, so the sum resolves the lobe.
    size_t level = 0;
    while (level + 1 < pyramid.size() && kPi / pyramid[level + 1].height <= 0.2 * alpha)
        ++level;
    const HdrImage& image = pyramid[level];
    const glm::dvec3 Rn = glm::normalize(R);
    const double elevationR = std::asin(std::clamp(Rn.y, -1.0, 1.0));
    const int yMin = std::max(0, int(std::floor((0.5 - (elevationR + cutoff) / kPi) * image.height)) - 1);
    const int yMax = std::min(image.height - 1, int(std::ceil((0.5 - (elevationR - cutoff) / kPi) * image.height)) + 1);
    glm::dvec3 sum(0.0);
    double weight = 0.0;
    const double cosCutoff = std::cos(cutoff);
    for (int y = yMin; y <= yMax; ++y) {
        const double dw = latLongPixelSolidAngle(y, image.width, image.height);
        for (int x = 0; x < image.width; ++x) {
            const glm::dvec3 l = latLongPixelDirection(x, y, image.width, image.height);
            const double NdotL = glm::dot(Rn, l);
            if (NdotL <= 0.0 || NdotL < cosCutoff)
                continue;
            const double NdotH = glm::dot(Rn, glm::normalize(Rn + l));
            const double w = brdf::distributionGgx(NdotH, alpha) * NdotL * dw;
            sum += glm::dvec3(image.at(x, y)) * w;
            weight += w;
        }
    }
    return weight > 0.0 ? sum / weight : sampleLatLongBilinear(pyramid.front(), R);
}

double prefilterLinearFactor(double roughness)
{
    if (roughness <= 0.0)
        return 1.0;
    const double alpha = roughness * roughness;
    // Simpson over the whole hemisphere of theta_l: c = int cos^2 D sin / int cos D sin (the 2 pi
    // cancels). GGX's tail is long: cutting it where D < 1e-4 D(0), as the reference sum does, drops
    // about 1% of the lobe and raises c by 0.0024 at r = 0.2.
    const int steps = 200000;
    const double h = 0.5 * kPi / steps;
    double num = 0.0, den = 0.0;
    for (int i = 0; i <= steps; ++i) {
        const double t = i * h;
        const double w = (i == 0 || i == steps) ? 1.0 : (i % 2 ? 4.0 : 2.0);
        const double D = brdf::distributionGgx(std::cos(t / 2.0), alpha);
        num += w * std::cos(t) * std::cos(t) * D * std::sin(t);
        den += w * std::cos(t) * D * std::sin(t);
    }
    return num / den;
}

std::vector<glm::dvec3> fibonacciDirections(int count)
{
    std::vector<glm::dvec3> dirs;
    const double golden = kPi * (3.0 - std::sqrt(5.0));
    for (int i = 0; i < count; ++i) {
        const double y = 1.0 - 2.0 * (i + 0.5) / count;
        const double r = std::sqrt(std::max(0.0, 1.0 - y * y));
        const double phi = golden * i;
        dirs.emplace_back(r * std::cos(phi), y, r * std::sin(phi));
    }
    return dirs;
}

} // namespace lookbench
