#include "ibl/bake_validation.h"

#include "ibl/brdf_lut.h"
#include "math/brdf_lut_reference.h"
#include "math/cube_map.h"
#include "math/ibl_reference.h"
#include "math/lat_long.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace lookbench {

std::vector<glm::vec3> readCubeLevel(GLuint cube, int level, int size)
{
    std::vector<glm::vec4> rgba(size_t(size) * size * 6);
    glGetTextureImage(cube, level, GL_RGBA, GL_FLOAT, GLsizei(rgba.size() * sizeof(glm::vec4)), rgba.data());
    std::vector<glm::vec3> rgb(rgba.size());
    std::transform(rgba.begin(), rgba.end(), rgb.begin(), [](const glm::vec4& v) { return glm::vec3(v); });
    return rgb;
}

CubeTexel cubeTexelForDirection(const glm::dvec3& d, int size)
{
    CubeTexel t{};
    double s = 0, tt = 0;
    cubeFaceFromDirection(d, &t.face, &s, &tt);
    t.x = std::clamp(int(s * size), 0, size - 1);
    t.y = std::clamp(int(tt * size), 0, size - 1);
    return t;
}

namespace {

struct ErrorAccumulator {
    double maxAbs = 0.0, sumSq = 0.0, maxRel = 0.0;
    int count = 0;
    double floor = 1e-6; // relative errors are taken against max(ref, floor)
    void add(const glm::dvec3& gpu, const glm::dvec3& ref, int channels = 3)
    {
        for (int c = 0; c < channels; ++c) {
            const double e = std::abs(gpu[c] - ref[c]);
            maxAbs = std::max(maxAbs, e);
            sumSq += e * e;
            maxRel = std::max(maxRel, e / std::max(std::abs(ref[c]), floor));
            ++count;
        }
    }
    void store(PassReport& r, int directions) const
    {
        r.maxAbsError = maxAbs;
        r.rmsError = count ? std::sqrt(sumSq / count) : 0.0;
        r.maxRelError = maxRel;
        r.referenceDirections = directions;
    }
};

PassReport* find(std::vector<PassReport>& reports, const std::string& name)
{
    for (auto& r : reports)
        if (r.name == name)
            return &r;
    return nullptr;
}

// Compares the cube texels nearest to `directions` with reference(texel direction).
template <typename Reference>
void measureCubeLevel(const std::vector<glm::vec3>& texels, int size, const std::vector<glm::dvec3>& directions,
                      double floor, PassReport& report, const Reference& reference)
{
    ErrorAccumulator acc;
    acc.floor = floor;
    for (const auto& d : directions) {
        const CubeTexel t = cubeTexelForDirection(d, size);
        acc.add(glm::dvec3(texels[(size_t(t.face) * size + t.y) * size + t.x]),
                reference(cubeTexelDirection(t.face, t.x, t.y, size)));
    }
    acc.store(report, int(directions.size()));
}

double meanRadiance(const HdrImage& image)
{
    double sum = 0.0;
    for (const auto& p : image.pixels)
        sum += (double(p.r) + p.g + p.b) / 3.0;
    return image.pixels.empty() ? 0.0 : sum / double(image.pixels.size());
}

// The irradiance reference sums L max(0, n.w) at pixel centres, which needs many pixels per
// hemisphere: a 1x1 or 2x1 HDRI has one pixel centre on the equator, so that rule returned 0 or twice
// the truth (reported errors of 1e5 %). The GPU reads such a source bilinearly into the cube, so the
// reference integrates the same bilinear reconstruction, sampled at 512 x 256.
HdrImage bilinearResample(const HdrImage& image, int width, int height)
{
    return makeHdrImage(width, height, [&](int x, int y) {
        return glm::vec3(sampleLatLongBilinear(image, latLongPixelDirection(x, y, width, height)));
    });
}

} // namespace

void measureBakeErrors(const HdrImage& source, const EnvironmentMaps& maps, const BakeSettings& settings,
                       std::vector<PassReport>& reports, int count)
{
    const std::vector<HdrImage> pyramid = latLongPyramid(source);
    const std::vector<glm::dvec3> directions = fibonacciDirections(count);
    const double floor = std::max(1e-6, 1e-3 * meanRadiance(source));

    if (PassReport* r = find(reports, "environment")) {
        const int size = maps.environmentSize;
        const auto texels = readCubeLevel(maps.environment.id(), 0, size);
        // The GPU read the source mip at this LOD; the reference reads the same pyramid level.
        const float lod = std::max(0.0f, std::log2(float(source.width) / (4.0f * float(size))));
        const size_t level = std::min(pyramid.size() - 1, size_t(std::lround(lod)));
        measureCubeLevel(texels, size, directions, floor, *r,
                         [&](const glm::dvec3& dir) { return sampleLatLongBilinear(pyramid[level], dir); });
    }
    if (PassReport* r = find(reports, "irradiance")) {
        const int size = maps.irradianceSize;
        const auto texels = readCubeLevel(maps.irradiance.id(), 0, size);
        // A 512-wide source resolves the cosine lobe far beyond the map's own resolution.
        size_t level = 0;
        while (level + 1 < pyramid.size() && pyramid[level].width > 512)
            ++level;
        const HdrImage resampled = pyramid[level].width < 256 ? bilinearResample(pyramid[level], 512, 256) : HdrImage{};
        const HdrImage& integrated = resampled.pixels.empty() ? pyramid[level] : resampled;
        measureCubeLevel(texels, size, directions, floor, *r,
                         [&](const glm::dvec3& n) { return irradianceReference(integrated, n); });
    }
    for (int m = 0; m < maps.prefilterLevels; ++m) {
        PassReport* r = find(reports, "prefilter_" + std::to_string(m));
        if (!r)
            continue;
        const int size = std::max(1, maps.prefilterSize >> m);
        const auto texels = readCubeLevel(maps.prefiltered.id(), m, size);
        const double roughness = maps.prefilterLevels > 1 ? double(m) / (maps.prefilterLevels - 1) : 0.0;
        // Roughness 0 is the environment at the prefilter's size: compare like the environment pass.
        const float lod = std::max(0.0f, std::log2(float(source.width) / (4.0f * float(size))));
        const size_t level0 = std::min(pyramid.size() - 1, size_t(std::lround(lod)));
        measureCubeLevel(texels, size, directions, floor, *r, [&](const glm::dvec3& R) {
            return m == 0 ? sampleLatLongBilinear(pyramid[level0], R) : prefilterReference(pyramid, R, roughness);
        });
    }
    (void)settings;
}

PassReport measureBrdfLutError(int texels, unsigned referenceSamples)
{
    int size = 0;
    const std::vector<float>& table = BrdfLut::table(&size);
    PassReport report;
    report.name = "brdf_lut";
    report.resolution = std::to_string(size) + "x" + std::to_string(size);
    report.samples = kBrdfLutSamples;
    // Corners, the grazing column (where half-vector sampling is worst) and a spread of the rest.
    std::vector<std::pair<int, int>> coords = {{0, 0}, {size - 1, 0}, {0, size - 1}, {size - 1, size - 1}};
    for (int i = 0; int(coords.size()) < texels; ++i) {
        const int y = (i * 37 + 5) % size;
        const int x = i % 3 == 0 ? (i / 3) % 4 : (i * 53 + 11) % size;
        coords.emplace_back(x, y);
    }
    ErrorAccumulator acc;
    acc.floor = 1e-3;
    for (const auto& [x, y] : coords) {
        const glm::dvec2 ref = integrateBrdfLut(brdfLutNdotV(x, size), brdfLutRoughness(y, size), referenceSamples,
                                                BrdfLutSampling::HalfVectors);
        const size_t i = (size_t(y) * size + x) * 2;
        acc.add(glm::dvec3(table[i], table[i + 1], 0.0), glm::dvec3(ref, 0.0), 2);
    }
    acc.store(report, int(coords.size()));
    return report;
}

} // namespace lookbench
