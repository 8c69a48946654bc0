#pragma once
// Scenes and models the renderer tests build in code, so each shows only what the test set up.

#include "gltf/model_data.h"
#include "scene/scene_description.h"

#include <memory>

namespace lookbench::test {

// No light, no plane and no model; the sphere faces the camera head on.
SceneDescription bareScene();

// A 2 x 2 quad facing +Z (or -Z when `facingAway`), emitting white, with one material.
std::shared_ptr<ModelData> quadModel(AlphaMode mode, float alpha, bool doubleSided, bool facingAway = false);

// Issue 22's stage: a sphere of `radius` whose centre is `height` above a 12 x 12 ground plane at
// y = 0, both in the edited material (grey 0.5, roughness 1), seen from 55 degrees above at
// distance 4, one sample per pixel (pixel centres, as the RayScene's AOVs), no light.
SceneDescription sphereOnGround(float radius, float height);

// A UV sphere (segments x rings facets) of `radius` centred at `centre`, as a model with glTF's
// default material: the preview sphere's shape for code paths that only models take.
std::shared_ptr<ModelData> sphereMeshModel(float radius, const glm::vec3& centre, int segments = 64, int rings = 32);

// An axis-aligned box from `lo` to `hi` as a model of 12 triangles with glTF's default material.
std::shared_ptr<ModelData> boxModel(const glm::vec3& lo, const glm::vec3& hi);

} // namespace lookbench::test
