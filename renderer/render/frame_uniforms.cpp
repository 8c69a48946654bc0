#include "render/frame_uniforms.h"

#include "scene/camera.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace lookbench::render {

FrameUniforms makeFrameUniforms(const SceneDescription& scene, int prefilterLevels, int width, int height,
                                const ViewWindow& window)
{
    FrameUniforms f;
    f.view = viewMatrix(scene.camera);
    f.projection = windowedProjection(scene.camera, window, width, height); // a tile's off-centre frustum when tiled
    f.viewProjection = f.projection * f.view;
    f.skyViewProjection = f.projection * glm::mat4(glm::mat3(f.view));
    f.skyInverseViewProjection = glm::inverse(f.skyViewProjection);
    // The environment is rotated by +angle about +Y; a world direction is looked up rotated back.
    f.environmentRotation =
        glm::rotate(glm::mat4(1.0f), glm::radians(-scene.environment.rotationDegrees), glm::vec3(0, 1, 0));
    f.cameraPosition = glm::vec4(cameraPosition(scene.camera), 1.0f);
    const float maxLod = float(std::max(prefilterLevels - 1, 0));
    const float blur = std::clamp(scene.environment.backgroundBlurRoughness, 0.0f, 1.0f);
    f.environment = glm::vec4(std::exp2(scene.environment.exposureEV) * scene.environment.intensity, maxLod,
                              blur * maxLod, float(int(scene.environment.background)));
    f.backgroundColor = glm::vec4(scene.environment.backgroundColor, 1.0f);
    f.lightPosition = glm::vec4(scene.light.position, 1.0f);
    // A disabled first light still leaves the punctual loop on when extra lights are enabled.
    f.lightRadiance = scene.light.enabled ? glm::vec4(scene.light.color * scene.light.intensity, 0.0f) : glm::vec4(0.0f);
    int extra = 0;
    for (const PointLight& l : scene.extraLights) {
        if (!l.enabled || extra == kMaxExtraPointLights)
            continue;
        f.extraLightPosition[extra] = glm::vec4(l.position, 1.0f);
        f.extraLightRadiance[extra] = glm::vec4(l.color * l.intensity, 0.0f);
        ++extra;
    }
    f.extraLightCount = glm::vec4(float(extra), 0.0f, 0.0f, 0.0f);
    // The window's NDC rectangle spans width x height pixels, so NDC -1 lies that far before it.
    const glm::vec2 span = window.ndcMax - window.ndcMin;
    if (span.x > 0.0f && span.y > 0.0f)
        f.pixelOrigin = glm::vec4(std::round((window.ndcMin.x + 1.0f) / span.x * float(width)),
                                  std::round((window.ndcMin.y + 1.0f) / span.y * float(height)), 0.0f, 0.0f);
    return f;
}

} // namespace lookbench::render
