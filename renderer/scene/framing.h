#pragma once
// Where the editor puts the camera, the ground plane and the preview sphere around a subject, as
// plain geometry (issue 19). "Fill" is measured on the subject's world box as the frame projects
// it: the larger of its width / viewport width and height / viewport height.

#include "scene/scene_description.h"

#include <glm/glm.hpp>

#include <optional>

namespace lookbench {

// What Frame visible and opening a model aim at: 70 % of the view, the rest left as room around it.
constexpr float kFrameFill = 0.7f;

struct Box {
    glm::vec3 min{0.0f};
    glm::vec3 max{0.0f};
};

// The projected rectangle of `box` in NDC (x0, y0, x1, y1), or nullopt if a corner is not in front
// of the eye.
std::optional<glm::vec4> projectedBox(const Camera& c, const Box& box, float aspect);
// max(width, height) of projectedBox() as fractions of the viewport; +inf when a corner is behind.
float projectedFill(const Camera& c, const Box& box, float aspect);

// Keeps yaw, pitch and field of view; moves the target and the distance so the box is centred and
// fills `fill` of the view, and the eye is outside the box's bounding sphere (never inside the
// subject, however thin it is). Near and far planes follow the distance.
void frameToFill(Camera& c, const Box& box, float aspect, float fill = kFrameFill);

// The subjects of a frame: the shown preview sphere and model (`modelWorld`: the model's world box,
// nullopt without one). The ground plane is the stage, not a subject, and is framed only when it is
// all there is. nullopt when nothing is shown.
std::optional<Box> subjectBounds(const SceneObjects& objects, const std::optional<Box>& modelWorld);

// The ground plane (its mesh spans [-0.5, 0.5] in x and z, so its scale is its side) under `box`: at
// its lowest y, centred on its footprint, square, its side kGroundFootprints times the footprint's
// larger half extent (so its front edge lies below the framed view, not across it) and holding
// `alsoHold`.
constexpr float kGroundFootprints = 6.0f;
Transform groundUnder(const Box& box, const std::optional<Box>& alsoHold = std::nullopt);
// The preview sphere (radius 1 before scaling) beside `box` on +x, resting on the box's lowest y,
// its radius a quarter of the box's largest dimension.
Transform sphereBeside(const Box& box);
// World box of the unit preview sphere under `t`.
Box sphereBox(const Transform& t);

// The editor's first view of the default scene in a viewport of `aspect`: the unit sphere on the
// ground at 60 % of the view, the ground in front of it.
constexpr float kDefaultViewFill = 0.6f;
Camera defaultEditorCamera(float fovYDegrees = Camera{}.fovYDegrees, float aspect = 16.0f / 9.0f);

} // namespace lookbench
