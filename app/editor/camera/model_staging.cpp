#include "editor/camera/model_staging.h"

#include "gltf/model_data.h"
#include "scene/transform.h"

namespace lookbench::editor {

std::optional<Box> modelWorldBox(const SceneObjects& objects, const ModelData* model)
{
    if (!model || model->instances.empty())
        return std::nullopt;
    Box box;
    transformBounds(toMatrix(objects.modelTransform), model->boundsMin, model->boundsMax, &box.min, &box.max);
    return box;
}

void stageModel(SceneDescription& scene, const ModelData& model)
{
    const std::optional<Box> box = modelWorldBox(scene.objects, &model);
    if (!box)
        return;
    scene.objects.showSphere = false;
    scene.objects.sphereTransform = sphereBeside(*box);
    // The ground holds the waiting sphere too, so showing it never leaves it floating off the edge.
    scene.objects.planeTransform = groundUnder(*box, sphereBox(scene.objects.sphereTransform));
}

} // namespace lookbench::editor
