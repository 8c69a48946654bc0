#include "math/sun_detection.h"

#include "math/constants.h"
#include "math/lat_long.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace lookbench {
namespace {

// A channel as the loaders leave it (image/hdr_image.h sanitiseImage): NaN, Inf and negative are 0.
float cleanChannel(float c)
{
    return std::isfinite(c) && c > 0.0f ? std::min(c, kMaxHdriRadiance) : 0.0f;
}

glm::vec3 cleanTexel(const glm::vec3& c)
{
    return {cleanChannel(c.r), cleanChannel(c.g), cleanChannel(c.b)};
}

// The 8 neighbours of (x, y) on the sphere: x wraps across the seam; above row 0 (below the last row)
// is the same row half a turn away, across the pole.
template <class Visit>
void forEachNeighbour(int x, int y, int w, int h, Visit&& visit)
{
    for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
            if (dx == 0 && dy == 0)
                continue;
            int nx = x + dx, ny = y + dy;
            if (ny < 0 || ny >= h) {
                ny = ny < 0 ? 0 : h - 1;
                nx += w / 2;
            }
            nx = ((nx % w) + w) % w;
            visit(std::uint32_t(ny) * std::uint32_t(w) + std::uint32_t(nx));
        }
}

// Grows `set` (texels marked `mark` in `state`) by one ring of unmarked texels; returns the ring.
std::vector<std::uint32_t> growRing(const std::vector<std::uint32_t>& frontier, std::vector<std::uint8_t>& state,
                                    std::uint8_t mark, int w, int h)
{
    std::vector<std::uint32_t> ring;
    for (std::uint32_t i : frontier)
        forEachNeighbour(int(i % std::uint32_t(w)), int(i / std::uint32_t(w)), w, h, [&](std::uint32_t n) {
            if (state[n] == 0) {
                state[n] = mark;
                ring.push_back(n);
            }
        });
    return ring;
}

double medianLuminance(const std::vector<float>& luminance)
{
    // Up to a million texels, evenly strided: the median of an 8K HDRI needs no copy of all of it.
    const size_t stride = std::max<size_t>(1, luminance.size() / (1u << 20));
    std::vector<float> sample;
    sample.reserve(luminance.size() / stride + 1);
    for (size_t i = 0; i < luminance.size(); i += stride)
        sample.push_back(luminance[i]);
    auto mid = sample.begin() + std::ptrdiff_t(sample.size() / 2);
    std::nth_element(sample.begin(), mid, sample.end());
    return *mid;
}

} // namespace

glm::vec3 SunLight::discRadiance() const
{
    const double solidAngle = kTwoPi * (1.0 - std::cos(double(angularRadius)));
    return solidAngle > 0.0 ? glm::vec3(glm::dvec3(irradiance) / solidAngle) : glm::vec3(0.0f);
}

double sunLuminance(const glm::vec3& rgb)
{
    return 0.2126 * rgb.r + 0.7152 * rgb.g + 0.0722 * rgb.b;
}

SunDetection detectSun(const HdrImage& image, const SunDetectionSettings& settings)
{
    SunDetection out;
    const int w = image.width, h = image.height;
    out.width = w;
    out.height = h;
    if (w < 4 || h < 2 || image.pixels.size() != size_t(w) * size_t(h)) {
        out.reason = "the image is too small to hold a sun (" + std::to_string(w) + "x" + std::to_string(h) + ")";
        return out;
    }
    std::vector<double> rowSolidAngle(static_cast<size_t>(h), 0.0);
    for (int y = 0; y < h; ++y)
        rowSolidAngle[size_t(y)] = latLongPixelSolidAngle(y, w, h);
    std::vector<float> luminance(image.pixels.size());
    double totalPower = 0.0, peak = 0.0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const size_t i = size_t(y) * size_t(w) + size_t(x);
            const float l = float(sunLuminance(cleanTexel(image.pixels[i])));
            luminance[i] = l;
            totalPower += double(l) * rowSolidAngle[size_t(y)];
            peak = std::max(peak, double(l));
        }
    if (!(peak > 0.0) || !(totalPower > 0.0)) {
        out.reason = "the environment is black";
        return out;
    }
    const double median = medianLuminance(luminance);
    out.peakOverMedian = median > 0.0 ? peak / median : std::numeric_limits<double>::infinity();

    // Regions above the geometric mean of sky and peak (a sun's disc, not its glow), and at least
    // 2 % of the peak (the anti-aliased rim joins by the dilation below).
    const double threshold = std::max(std::sqrt(peak * std::max(median, peak * 1e-12)), 0.02 * peak);
    std::vector<std::uint8_t> state(luminance.size(), 0); // 0 free, 1 candidate, 2 visited, 3 rim, 4 ring
    std::vector<std::uint32_t> best, stack, component;
    double bestPower = -1.0, secondPower = 0.0;
    for (std::uint32_t start = 0; start < luminance.size(); ++start) {
        if (state[start] != 0 || luminance[start] < threshold)
            continue;
        component.clear();
        stack.assign(1, start);
        state[start] = 2;
        double power = 0.0;
        while (!stack.empty()) {
            const std::uint32_t i = stack.back();
            stack.pop_back();
            component.push_back(i);
            power += double(luminance[i]) * rowSolidAngle[i / std::uint32_t(w)];
            forEachNeighbour(int(i % std::uint32_t(w)), int(i / std::uint32_t(w)), w, h, [&](std::uint32_t n) {
                if (state[n] == 0 && luminance[n] >= threshold) {
                    state[n] = 2;
                    stack.push_back(n);
                }
            });
        }
        if (power > bestPower) {
            secondPower = std::max(bestPower, 0.0);
            bestPower = power;
            best = component;
        } else {
            secondPower = std::max(secondPower, power);
        }
    }
    // Only the chosen region stays marked; the rim and the ring are grown around it.
    std::fill(state.begin(), state.end(), 0);
    for (std::uint32_t i : best)
        state[i] = 1;
    std::vector<std::uint32_t> rim = growRing(best, state, 3, w, h);
    std::vector<std::uint32_t> region = best;
    region.insert(region.end(), rim.begin(), rim.end());
    // The sky level: the mean of two rings beyond the rim.
    std::vector<std::uint32_t> ring = growRing(rim, state, 4, w, h);
    const std::vector<std::uint32_t> outer = growRing(ring, state, 4, w, h);
    ring.insert(ring.end(), outer.begin(), outer.end());
    glm::dvec3 fillSum(0.0);
    double fillWeight = 0.0;
    for (std::uint32_t i : ring) {
        const double dw = rowSolidAngle[i / std::uint32_t(w)];
        fillSum += glm::dvec3(cleanTexel(image.pixels[i])) * dw;
        fillWeight += dw;
    }
    out.fill = fillWeight > 0.0 ? glm::vec3(fillSum / fillWeight) : glm::vec3(0.0f);

    // The excess over the fill: the sun's irradiance, centroid and spread.
    glm::dvec3 irradiance(0.0), centroid(0.0);
    double excessPower = 0.0;
    for (std::uint32_t i : region) {
        const glm::vec3 c = cleanTexel(image.pixels[i]);
        const glm::dvec3 excess = glm::dvec3(c - glm::min(c, out.fill));
        const double dw = rowSolidAngle[i / std::uint32_t(w)];
        const double weight = sunLuminance(glm::vec3(excess)) * dw;
        irradiance += excess * dw;
        excessPower += weight;
        centroid += weight * latLongPixelDirection(int(i % std::uint32_t(w)), int(i / std::uint32_t(w)), w, h);
    }
    out.texels = std::move(region);
    out.powerShare = excessPower / totalPower;
    out.dominance = secondPower > 0.0 ? bestPower / secondPower : std::numeric_limits<double>::infinity();
    if (!(excessPower > 0.0) || glm::length(centroid) <= 0.0) {
        out.reason = "no texel stands above its surroundings";
        return out;
    }
    const glm::dvec3 direction = glm::normalize(centroid);
    double moment = 0.0, footprint = 0.0;
    for (std::uint32_t i : out.texels) {
        const int x = int(i % std::uint32_t(w)), y = int(i / std::uint32_t(w));
        const glm::vec3 c = cleanTexel(image.pixels[size_t(i)]);
        const double weight = sunLuminance(c - glm::min(c, out.fill)) * rowSolidAngle[size_t(y)];
        const glm::dvec3 d = latLongPixelDirection(x, y, w, h);
        const double angle = std::acos(std::clamp(glm::dot(d, direction), -1.0, 1.0));
        // A texel spreads its value over its own footprint: (width^2 + height^2) / 12 of squared angle.
        const double across = kTwoPi / w * std::cos(std::asin(std::clamp(d.y, -1.0, 1.0)));
        const double along = kPi / h;
        moment += weight * angle * angle;
        footprint += weight * (across * across + along * along) / 12.0;
    }
    const double spread = 2.0 * (moment - footprint) / excessPower;
    // A sun smaller than its texels: a quarter texel, the finest size the image can tell.
    const double radius = std::max(std::sqrt(std::max(spread, 0.0)), 0.25 * kPi / h);
    out.angularRadiusDegrees = radius * 180.0 / kPi;

    char buffer[160];
    if (out.powerShare < settings.minPowerShare) {
        std::snprintf(buffer, sizeof buffer, "the brightest region carries %.1f %% of the light (a sun: at least %.0f %%)",
                      100.0 * out.powerShare, 100.0 * settings.minPowerShare);
        out.reason = buffer;
    } else if (out.dominance < settings.minDominance) {
        std::snprintf(buffer, sizeof buffer,
                      "no light dominates (the brightest region has %.2f times the power of the next; a sun: at least %.0f)",
                      out.dominance, settings.minDominance);
        out.reason = buffer;
    } else if (out.peakOverMedian < settings.minPeakOverMedian) {
        std::snprintf(buffer, sizeof buffer, "the peak is only %.1f times the median texel (a sun: at least %.0f)",
                      out.peakOverMedian, settings.minPeakOverMedian);
        out.reason = buffer;
    } else if (out.angularRadiusDegrees > settings.maxAngularRadiusDegrees) {
        std::snprintf(buffer, sizeof buffer, "the brightest region is %.1f degrees wide in radius (a sun: at most %.0f)",
                      out.angularRadiusDegrees, settings.maxAngularRadiusDegrees);
        out.reason = buffer;
    }
    if (!out.reason.empty())
        return out;
    out.sun.present = true;
    out.sun.direction = glm::vec3(direction);
    out.sun.angularRadius = float(radius);
    out.sun.irradiance = glm::vec3(irradiance);
    return out;
}

std::string describeSun(const SunDetection& detection)
{
    if (!detection.sun.present)
        return "no sun found: " + detection.reason;
    const glm::vec3 d = detection.sun.direction;
    const double elevation = std::asin(std::clamp(double(d.y), -1.0, 1.0)) * 180.0 / kPi;
    const double azimuth = std::atan2(double(d.z), double(d.x)) * 180.0 / kPi;
    const glm::vec3 e = detection.sun.irradiance;
    char buffer[200];
    std::snprintf(buffer, sizeof buffer,
                  "sun %.1f deg up, azimuth %.1f deg, radius %.2f deg, irradiance %.3g %.3g %.3g (%.0f %% of the light)",
                  elevation, azimuth, detection.angularRadiusDegrees, double(e.r), double(e.g), double(e.b),
                  100.0 * detection.powerShare);
    return buffer;
}

} // namespace lookbench
