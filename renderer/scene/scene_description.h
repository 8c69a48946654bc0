#pragma once
// Everything one frame depends on, as plain values. The editor's document fills it; `lookbench render`
// fills it from the command line. The renderer compares it with the previous frame's to decide what
// must be redone (nothing re-bakes on a material edit; a new HDRI path re-bakes).

#include "display/display_settings.h"
#include "material/material.h"

#include <glm/glm.hpp>

#include <string>
#include <vector>

namespace lookbench {

enum class BackgroundMode { Environment, BlurredEnvironment, SolidColor };

struct EnvironmentSettings {
    std::string hdriPath;          // empty: the built-in default HDRI
    float rotationDegrees = 0.0f;  // about +Y, applied to skybox, diffuse and specular alike
    float exposureEV = 0.0f;       // scales the environment's radiance by 2^EV (not the camera)
    float intensity = 1.0f;        // linear multiplier on top of exposure
    BackgroundMode background = BackgroundMode::Environment;
    float backgroundBlurRoughness = 0.5f; // which prefilter roughness the blurred background shows
    glm::vec3 backgroundColor{0.18f};
    bool operator==(const EnvironmentSettings&) const = default;
};

struct PointLight {
    bool enabled = true;
    glm::vec3 position{2.0f, 3.0f, 2.0f};
    glm::vec3 color{1.0f};
    float intensity = 20.0f;       // radiant intensity scale: radiance = color * intensity / d^2
    bool operator==(const PointLight&) const = default;
};

struct Transform {
    glm::vec3 position{0.0f};
    glm::vec3 rotationDegrees{0.0f}; // XYZ Euler, applied Z then Y then X... see toMatrix()
    glm::vec3 scale{1.0f};
    bool operator==(const Transform&) const = default;
};

struct SceneObjects {
    bool showSphere = true;
    bool showPlane = false;
    bool showModel = true;          // only if a model is loaded
    Transform sphereTransform{};
    Transform planeTransform{glm::vec3(0.0f, -1.0f, 0.0f), glm::vec3(0.0f), glm::vec3(3.0f, 1.0f, 3.0f)};
    Transform modelTransform{};
    std::string modelPath;          // glTF / glb, empty for none
    bool applyMaterialToModel = false; // false: the model's own materials
    bool operator==(const SceneObjects&) const = default;
};

struct Camera {
    glm::vec3 target{0.0f};
    float distance = 3.2f;
    float yawDegrees = 0.0f;        // about +Y; 0 looks from +Z toward -Z
    float pitchDegrees = 10.0f;
    float fovYDegrees = 40.0f;
    float nearPlane = 0.05f;
    float farPlane = 200.0f;
    bool operator==(const Camera&) const = default;
};

struct RenderOptions {
    int msaaSamples = 4;
    bool multiScatter = true;       // energy compensation (Fdez-Aguera); off shows single-scatter darkening
    bool operator==(const RenderOptions&) const = default;
};

// The scene's first point light is `light` (the one the editor edits, with a gizmo and parallax
// shadows); `extraLights` adds up to this many more, shaded the same way but with neither (the
// benchmark's 7 x 7 sphere grid is lit by 4 lights in all).
constexpr int kMaxExtraPointLights = 3;

struct SceneDescription {
    Material material;
    EnvironmentSettings environment;
    PointLight light;
    std::vector<PointLight> extraLights; // at most kMaxExtraPointLights are drawn, the rest are ignored
    SceneObjects objects;
    Camera camera;
    DisplaySettings display;
    RenderOptions options;
    bool operator==(const SceneDescription&) const = default;
};

} // namespace lookbench
