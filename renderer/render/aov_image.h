#pragma once
// Arbitrary output variables of `lookbench render --aov` (issue 22): per pixel, one ray from the eye
// through the pixel centre, cast against the RayScene (the exact sphere and plane, the model's
// triangles: what the reference mode traces), so a render can be checked against geometry.
//
//   position  world position of the hit
//   normal    world shading normal (analytic on the sphere and plane, interpolated vertex normals
//             on the model; normal maps are not applied)
//   albedo    base colour factor of the material hit (base colour maps are not sampled)
//   depth     linear view distance |hit - eye| in all three channels
// RGB is 0 and alpha (coverage) 0 where the ray hits nothing; alpha is 1 on a hit. Plain C++.

#include "render/ray_scene.h"
#include "scene/scene_description.h"

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace lookbench::render {

enum class AovKind { Position, Normal, Albedo, Depth };

std::optional<AovKind> aovFromName(std::string_view name); // "position", "normal", "albedo", "depth"
const char* aovName(AovKind kind);

// RGBA floats, rows from the TOP, width x height.
std::vector<float> renderAov(const SceneDescription& scene, const RayScene& rays, AovKind kind, int width, int height);

// A four-channel 32-bit float OpenEXR (R, G, B, A), written atomically. Returns "" or "<path>: <reason>".
std::string writeRgbaFloatExr(const std::string& path, int width, int height, const std::vector<float>& rgba,
                              const std::vector<std::pair<std::string, std::string>>& attributes);

} // namespace lookbench::render
