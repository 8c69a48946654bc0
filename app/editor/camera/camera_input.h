#pragma once
// Maps mouse and keyboard input (pixels, wheel notches, key presses) to the renderer's orbit camera
// math (renderer/scene/camera.h), so the viewport's input handling is testable without a window.

#include "scene/scene_description.h"

#include <glm/glm.hpp>

namespace lookbench::editor {

struct CameraInputSpeeds {
    float degreesPerPixel = 0.3f;  // orbit
    float zoomPerNotch = 1.1f;     // one wheel notch (120 angle-delta units) divides the distance by this
    float degreesPerKeyPress = 5.0f;
};

// A drag by (dx, dy) logical pixels: right turns the object right, down looks from higher.
void orbitByPixels(Camera& camera, float dxPixels, float dyPixels, const CameraInputSpeeds& speeds = {});
// Moves the target so the point under the cursor follows it in a viewport of the given logical size.
void panByPixels(Camera& camera, float dxPixels, float dyPixels, float widthPixels, float heightPixels);
// Positive notches move closer.
void zoomByNotches(Camera& camera, float notches, const CameraInputSpeeds& speeds = {});

// Keyboard navigation: arrows orbit, +/- zoom. Each press is one step.
enum class CameraKey { Left, Right, Up, Down, ZoomIn, ZoomOut };
void applyCameraKey(Camera& camera, CameraKey key, const CameraInputSpeeds& speeds = {});

} // namespace lookbench::editor
