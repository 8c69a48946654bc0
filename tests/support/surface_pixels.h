#pragma once
// The surface under each covered pixel of a scene, ray cast through the pixel centres (the position
// and normal AOVs, render/aov_image.h), with the view direction from the camera: what the tests that
// compare a shaded pixel with a C++ twin evaluate the twin at.

#include "scene/scene_description.h"

#include <glm/glm.hpp>

#include <vector>

namespace lookbench::test {

struct SurfacePixel {
    int x = 0, y = 0;   // the pixel, indexed as HdrFrame::at and the AOV images are
    glm::dvec3 N, V;     // unit normal and unit direction to the eye
    double NdotV = 0.0;
};

// Every pixel the scene's objects cover in a width x height frame (the analytic sphere and plane, the
// model's triangles); the analytic silhouette lies a little outside the tessellated one.
std::vector<SurfacePixel> surfacePixels(const SceneDescription& scene, int width, int height);

} // namespace lookbench::test
