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

} // namespace lookbench::test
