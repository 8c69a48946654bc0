#pragma once
// Shadow catcher (issue 22, USE_SHADOW_CATCHER): the ground shows only what the objects take from its
// light. Its shading is evaluated twice, with and without the objects' shadows and occlusion; the
// luminance ratio shadowed / unshadowed is what the background keeps. The plane writes premultiplied
// black at opacity 1 - ratio over the background (blend ONE, ONE_MINUS_SRC_ALPHA), so an opaque frame
// shows background * ratio and a transparent export gets alpha = opacity with black colour.
// C++ twin of shadowCatcherOpacity() in shaders/pbr/shadow_catcher.glsl.

#include <glm/glm.hpp>

#include <algorithm>

namespace lookbench::math {

// Rec. 709 luminance of scene-linear RGB (CONVENTIONS.md).
inline double catcherLuminance(const glm::dvec3& rgb)
{
    return 0.2126 * rgb.r + 0.7152 * rgb.g + 0.0722 * rgb.b;
}

// Opacity of the shadow: 1 - shadowed / unshadowed in luminance, in [0, 1]. A receiver with no light
// at all (unshadowed luminance below 1e-8) has no shadow to show: 0.
inline double shadowCatcherOpacity(const glm::dvec3& shadowed, const glm::dvec3& unshadowed)
{
    const double lit = catcherLuminance(unshadowed);
    if (!(lit > 1e-8))
        return 0.0;
    return std::clamp(1.0 - catcherLuminance(shadowed) / lit, 0.0, 1.0);
}

// What an opaque frame shows at a catcher pixel: the background under the shadow.
inline glm::dvec3 shadowCatcherOver(const glm::dvec3& background, double opacity)
{
    return background * (1.0 - opacity);
}

} // namespace lookbench::math
