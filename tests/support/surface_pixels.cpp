#include "support/surface_pixels.h"

#include "render/aov_image.h"
#include "render/ray_scene.h"
#include "scene/camera.h"

namespace lookbench::test {

std::vector<SurfacePixel> surfacePixels(const SceneDescription& scene, int width, int height)
{
    const render::RayScene rays(scene, nullptr);
    const auto pos = render::renderAov(scene, rays, render::AovKind::Position, width, height);
    const auto nrm = render::renderAov(scene, rays, render::AovKind::Normal, width, height);
    const glm::dvec3 eye(cameraPosition(scene.camera));
    std::vector<SurfacePixel> out;
    for (int i = 0; i < width * height; ++i) {
        const size_t k = size_t(i) * 4;
        if (pos[k + 3] == 0.0f)
            continue;
        SurfacePixel s;
        s.x = i % width;
        s.y = i / width;
        s.N = glm::normalize(glm::dvec3(nrm[k], nrm[k + 1], nrm[k + 2]));
        s.V = glm::normalize(eye - glm::dvec3(pos[k], pos[k + 1], pos[k + 2]));
        s.NdotV = glm::dot(s.N, s.V);
        out.push_back(s);
    }
    return out;
}

} // namespace lookbench::test
