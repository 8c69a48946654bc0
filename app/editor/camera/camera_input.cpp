#include "editor/camera/camera_input.h"

#include "scene/camera.h"

#include <algorithm>
#include <cmath>

namespace lookbench::editor {

void orbitByPixels(Camera& camera, float dxPixels, float dyPixels, const CameraInputSpeeds& speeds)
{
    // Dragging right swings the eye the other way round the target, so the object seems to follow the mouse.
    lookbench::orbit(camera, -dxPixels * speeds.degreesPerPixel, dyPixels * speeds.degreesPerPixel);
}

void panByPixels(Camera& camera, float dxPixels, float dyPixels, float widthPixels, float heightPixels)
{
    const float w = std::max(widthPixels, 1.0f);
    const float h = std::max(heightPixels, 1.0f);
    lookbench::pan(camera, dxPixels / w, dyPixels / h, w / h);
}

void zoomByNotches(Camera& camera, float notches, const CameraInputSpeeds& speeds)
{
    lookbench::zoom(camera, std::pow(speeds.zoomPerNotch, -notches));
}

void applyCameraKey(Camera& camera, CameraKey key, const CameraInputSpeeds& speeds)
{
    const float step = speeds.degreesPerKeyPress;
    switch (key) {
    case CameraKey::Left: lookbench::orbit(camera, -step, 0.0f); break;
    case CameraKey::Right: lookbench::orbit(camera, step, 0.0f); break;
    case CameraKey::Up: lookbench::orbit(camera, 0.0f, step); break;
    case CameraKey::Down: lookbench::orbit(camera, 0.0f, -step); break;
    case CameraKey::ZoomIn: zoomByNotches(camera, 1.0f, speeds); break;
    case CameraKey::ZoomOut: zoomByNotches(camera, -1.0f, speeds); break;
    }
}

} // namespace lookbench::editor
