#pragma once
// The difference view's signed heat map (shaders/reference/heatmap.glsl is the GLSL twin), for the
// editor's scale bar and the tests. s in [-1, 1] (relative luminance error / range): 0 black,
// positive red -> yellow -> white (real-time brighter than the reference), negative
// blue -> cyan -> white (real-time darker). Display code values in [0, 1].

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>

namespace lookbench {

inline glm::vec3 differenceHeatColour(float s)
{
    const float u = std::clamp(std::abs(s), 0.0f, 1.0f) * 3.0f;
    const glm::vec3 ramp(std::clamp(u, 0.0f, 1.0f), std::clamp(u - 1.0f, 0.0f, 1.0f), std::clamp(u - 2.0f, 0.0f, 1.0f));
    return s >= 0.0f ? ramp : glm::vec3(ramp.z, ramp.y, ramp.x);
}

// (Y_realtime - Y_reference) / max(Y_reference, 1e-3), Rec.709 luminance.
inline float relativeLuminanceError(const glm::vec3& realtime, const glm::vec3& reference)
{
    const glm::vec3 rec709(0.2126f, 0.7152f, 0.0722f);
    const float yRef = glm::dot(reference, rec709);
    return (glm::dot(realtime, rec709) - yRef) / std::max(yRef, 1e-3f);
}

} // namespace lookbench
