#pragma once
// Everything one frame depends on, as plain values. The editor's document fills it; `lookbench render`
// fills it from the command line. The renderer compares it with the previous frame's to decide what
// must be redone (nothing re-bakes on a material edit; a new HDRI path re-bakes).

#include "core/display_settings.h"
#include "material/material.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <array>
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
    // Issue 22 (docs/hdri-sun.md): bake the HDRI without its sun and light with the sun as a
    // directional light of its angular size (only when the HDRI has one), casting a shadow map.
    bool splitSun = false;
    bool sunShadows = true;
    bool operator==(const EnvironmentSettings&) const = default;
};

struct PointLight {
    bool enabled = true;
    glm::vec3 position{2.0f, 3.0f, 2.0f};
    glm::vec3 color{1.0f};
    float intensity = 20.0f;       // radiant intensity scale: radiance = color * intensity / d^2
    // Real-time shadows of the first light (issue 22, render/shadow_frustum.h): a shadow map with
    // PCSS soft edges as wide as a light disc of this radius (world units) casts.
    bool castsShadows = false;
    float size = 0.05f;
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
    // Issue 22: the plane shows only the shadows over the background (math/shadow_catcher.h).
    bool shadowCatcher = false;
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
    // Issue 22: the preview sphere occludes the environment of what is around it (the ground), by the
    // exact cosine-weighted fraction of the sky it hides (render/contact_occlusion.h).
    bool contactOcclusion = false;
    // The environment's specular lobe by filtered importance sampling (64 taps of the prefiltered map
    // along the true lobe, shaders/pbr/sampled_specular.glsl) instead of the split sum's one lookup:
    // the lobe's stretch at grazing angles and its multiple scattering shaped as the reference shapes
    // them (docs/ibl.md). The editor draws the frames of a drag (any size) with the split sum and samples
    // the frame after it; the renderer itself draws what the option says.
    bool sampledSpecular = false;
    bool operator==(const RenderOptions&) const = default;
};

// A side-by-side comparison of display looks on one HDR frame: the scene is rendered once and only the
// display pass runs per pane. Pane 0 is always `SceneDescription::display` (the Display panel's main
// settings, so turning the comparison on keeps the look the user was working on); `otherPanes` hold
// panes 1..3 (a wipe uses pane 1 on the right, a quad panes 1..3 in reading order after the top-left).
struct CompareView {
    enum class Mode { Off, Wipe, Quad };
    Mode mode = Mode::Off;
    float divider = 0.5f; // wipe: fraction of the width where the right pane starts
    std::array<DisplaySettings, 3> otherPanes{};
    bool operator==(const CompareView&) const = default;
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
    CompareView compare;
    RenderOptions options;
    bool operator==(const SceneDescription&) const = default;
};

// The display settings of comparison pane `index` (0..3; 0 is scene.display).
inline const DisplaySettings& comparePaneSettings(const SceneDescription& scene, int index)
{
    return index <= 0 ? scene.display : scene.compare.otherPanes[size_t(std::min(index, 3) - 1)];
}

// The panes the display pass draws for `scene`: one whole-target pane when the comparison is off.
inline std::vector<DisplayPane> comparePanes(const SceneDescription& scene)
{
    switch (scene.compare.mode) {
    case CompareView::Mode::Wipe:
        return wipePanes(scene.display, scene.compare.otherPanes[0], scene.compare.divider);
    case CompareView::Mode::Quad:
        return quadPanes({scene.display, scene.compare.otherPanes[0], scene.compare.otherPanes[1],
                          scene.compare.otherPanes[2]});
    case CompareView::Mode::Off: break;
    }
    return {DisplayPane{0.0f, 1.0f, 0.0f, 1.0f, scene.display}};
}

} // namespace lookbench
