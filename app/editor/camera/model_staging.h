#pragma once
// What opening a model does to the stage around it, in the "Open model" undo step: the preview
// sphere is hidden and waits beside the model (the Object panel's Sphere toggle brings it back
// there), and the ground plane moves under the model's bounds, scaled to its footprint. The camera
// is framed after it (navigation, not undoable).

#include "scene/framing.h"
#include "scene/scene_description.h"

#include <optional>

namespace lookbench {
struct ModelData;
}

namespace lookbench::editor {

// The world box of `model` under the scene's model transform; nullopt without instances.
std::optional<Box> modelWorldBox(const SceneObjects& objects, const ModelData* model);

void stageModel(SceneDescription& scene, const ModelData& model);

} // namespace lookbench::editor
