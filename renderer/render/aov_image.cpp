#include "render/aov_image.h"

#include "core/atomic_file.h"
#include "scene/camera.h"

#include <OpenImageIO/imageio.h>

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <limits>

namespace lookbench::render {

std::optional<AovKind> aovFromName(std::string_view name)
{
    for (AovKind k : {AovKind::Position, AovKind::Normal, AovKind::Albedo, AovKind::Depth})
        if (name == aovName(k))
            return k;
    return std::nullopt;
}

const char* aovName(AovKind kind)
{
    switch (kind) {
    case AovKind::Position: return "position";
    case AovKind::Normal: return "normal";
    case AovKind::Albedo: return "albedo";
    case AovKind::Depth: return "depth";
    }
    return "position";
}

std::vector<float> renderAov(const SceneDescription& scene, const RayScene& rays, AovKind kind, int width, int height)
{
    std::vector<float> out(std::size_t(std::max(width, 0)) * std::size_t(std::max(height, 0)) * 4, 0.0f);
    if (width <= 0 || height <= 0)
        return out;
    // In double: the pixel's ray through the inverse view-projection, from the eye.
    const glm::dmat4 inverse = glm::inverse(glm::dmat4(projectionMatrix(scene.camera, float(width) / float(height))) *
                                            glm::dmat4(viewMatrix(scene.camera)));
    const glm::dvec3 eye(cameraPosition(scene.camera));
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const double ndcX = (double(x) + 0.5) / double(width) * 2.0 - 1.0;
            const double ndcY = 1.0 - (double(y) + 0.5) / double(height) * 2.0;
            const glm::dvec4 farPoint = inverse * glm::dvec4(ndcX, ndcY, 1.0, 1.0);
            const glm::dvec3 direction = glm::normalize(glm::dvec3(farPoint) / farPoint.w - eye);
            const auto hit = rays.closestHit(glm::vec3(eye), glm::vec3(direction), std::numeric_limits<float>::max());
            if (!hit)
                continue;
            glm::vec3 value(0.0f);
            switch (kind) {
            case AovKind::Position: value = hit->position; break;
            case AovKind::Normal: value = hit->normal; break;
            case AovKind::Albedo: value = hit->baseColor; break;
            case AovKind::Depth: value = glm::vec3(hit->t); break;
            }
            float* px = &out[(std::size_t(y) * std::size_t(width) + std::size_t(x)) * 4];
            px[0] = value.x;
            px[1] = value.y;
            px[2] = value.z;
            px[3] = 1.0f;
        }
    return out;
}

std::string writeRgbaFloatExr(const std::string& path, int width, int height, const std::vector<float>& rgba,
                              const std::vector<std::pair<std::string, std::string>>& attributes)
{
    if (rgba.size() != std::size_t(width) * std::size_t(height) * 4)
        return path + ": internal error: " + std::to_string(rgba.size()) + " values for " + std::to_string(width) +
               "x" + std::to_string(height) + " RGBA";
    return replaceFileAtomically(path, [&](const std::filesystem::path& temp) -> std::string {
        auto out = OIIO::ImageOutput::create("openexr");
        if (!out)
            return "OpenEXR writer unavailable: " + OIIO::geterror();
        OIIO::ImageSpec spec(width, height, 4, OIIO::TypeDesc::FLOAT);
        spec.alpha_channel = 3;
        spec.attribute("compression", "zip");
        for (const auto& [key, value] : attributes)
            spec.attribute(key, value);
        if (!out->open(temp.string(), spec))
            return out->geterror();
        if (!out->write_image(OIIO::TypeDesc::FLOAT, rgba.data()))
            return out->geterror();
        if (!out->close())
            return out->geterror();
        return {};
    });
}

} // namespace lookbench::render
