#include "material/procedural/texture_set.h"

#include "core/atomic_file.h"

#include <OpenImageIO/imageio.h>

#include <cmath>
#include <cstdint>

namespace lookbench::procedural {
namespace fs = std::filesystem;

float encodeSrgb(float linear)
{
    const float c = glm::clamp(linear, 0.0f, 1.0f);
    return c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}

std::vector<glm::vec3> normalsFromHeight(const std::vector<float>& height, int size, float depth)
{
    std::vector<glm::vec3> normals(height.size());
    // d(depth * h)/du with du = 2 / size between the two neighbours.
    const float slopeScale = depth * float(size) * 0.5f;
    auto h = [&](int x, int row) { return height[size_t((row + size) % size) * size_t(size) + size_t((x + size) % size)]; };
    for (int row = 0; row < size; ++row)
        for (int x = 0; x < size; ++x) {
            const float dhdu = (h(x + 1, row) - h(x - 1, row)) * slopeScale;
            // Rows grow downward; +Y of the normal map points up the image, hence the sign.
            const float dhdUp = (h(x, row - 1) - h(x, row + 1)) * slopeScale;
            normals[size_t(row) * size_t(size) + size_t(x)] = glm::normalize(glm::vec3(-dhdu, -dhdUp, 1.0f));
        }
    return normals;
}

namespace {

template <typename T>
std::string writePng(const fs::path& path, int size, int channels, const std::vector<T>& data, bool srgb)
{
    return replaceFileAtomically(path, [&](const fs::path& temp) -> std::string {
        auto out = OIIO::ImageOutput::create(temp.string());
        if (!out)
            return "no PNG writer: " + OIIO::geterror();
        OIIO::ImageSpec spec(size, size, channels, sizeof(T) == 1 ? OIIO::TypeDesc::UINT8 : OIIO::TypeDesc::UINT16);
        spec.attribute("oiio:ColorSpace", srgb ? "sRGB" : "Linear");
        // zlib level 3, not the default 6: the preset library generates with much less CPU time for
        // slightly larger files (measured: docs/performance.md).
        spec.attribute("png:compressionLevel", 3);
        if (!out->open(temp.string(), spec))
            return out->geterror();
        const bool ok = out->write_image(spec.format, data.data()) && out->close();
        return ok ? std::string() : out->geterror();
    });
}

std::uint8_t to8(float v)
{
    return std::uint8_t(std::lround(glm::clamp(v, 0.0f, 1.0f) * 255.0f));
}

} // namespace

std::string writeTextureSet(const TextureSet& set, const fs::path& folder)
{
    std::error_code ec;
    fs::create_directories(folder, ec);
    if (ec)
        return folder.string() + ": cannot create folder: " + ec.message();
    const size_t n = size_t(set.size) * size_t(set.size);
    std::vector<std::uint8_t> albedo(n * 3), orm(n * 3), normal(n * 3);
    std::vector<std::uint16_t> height(n);
    const std::vector<glm::vec3> normals = normalsFromHeight(set.height, set.size, set.depth);
    for (size_t i = 0; i < n; ++i) {
        for (int c = 0; c < 3; ++c) {
            albedo[i * 3 + size_t(c)] = to8(encodeSrgb(set.albedo[i][c]));
            normal[i * 3 + size_t(c)] = to8(normals[i][c] * 0.5f + 0.5f);
        }
        orm[i * 3 + 0] = to8(set.occlusion[i]);
        orm[i * 3 + 1] = to8(set.roughness[i]);
        orm[i * 3 + 2] = to8(set.metallic[i]);
        height[i] = std::uint16_t(std::lround(glm::clamp(set.height[i], 0.0f, 1.0f) * 65535.0f));
    }
    for (const auto& error : {writePng(folder / kAlbedoFile, set.size, 3, albedo, true),
                              writePng(folder / kOrmFile, set.size, 3, orm, false),
                              writePng(folder / kNormalFile, set.size, 3, normal, false),
                              writePng(folder / kHeightFile, set.size, 1, height, false)})
        if (!error.empty())
            return error;
    return {};
}

} // namespace lookbench::procedural
