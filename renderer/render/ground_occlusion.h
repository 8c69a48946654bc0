#pragma once
// Contact lighting from a model (issue 22, USE_MODEL_OCCLUSION): the cosine-weighted fraction of the
// ground's sky that the model hides, baked once per model and pose into a square map over the ground
// around the model, by rays against the model's BVH (render/ray_scene.h, the reference's own
// geometry). A frame reads it with one bilinear tap (shaders/pbr/model_occlusion.glsl); outside the
// map the model hides under 0.5 % of the sky and the term is 0. Plain C++: this is also the CPU twin
// of the shader's look-up (sampleGroundOcclusion).
//
// Map: `size` x `size` texels over a square of the plane, centred under the model's world box, half
// side = the box's footprint half-extent + 2.5 x its top's height above the plane (where a sphere
// hides 0.4 % of the sky). Each texel centre casts `raysPerTexel` cosine-distributed rays (a
// stratified grid, shifted per texel by a hash so neighbouring texels' errors are independent) from
// just above the plane.

#include "gltf/model_data.h"
#include "scene/scene_description.h"

#include <glm/glm.hpp>

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

namespace lookbench::render {

struct GroundOcclusionSettings {
    int size = 64;         // texels per side
    int raysPerTexel = 256; // rounded to a square of strata
    bool operator==(const GroundOcclusionSettings&) const = default;
};

struct GroundOcclusionMap {
    int size = 0;                   // 0: no map (no model over the plane); the term is then 0
    glm::mat4 uvFromWorld{1.0f};    // world position -> (u, v) in xy; [0, 1]^2 is the map
    std::vector<float> occlusion;   // size x size, row v = 0 first: the fraction of the sky hidden
    bool empty() const { return size == 0; }
};

// What the map depends on: the model's triangles, its transform and the plane's.
struct GroundOcclusionInputs {
    const ModelData* model = nullptr;
    Transform modelTransform;
    Transform planeTransform;
    GroundOcclusionSettings settings;
    bool operator==(const GroundOcclusionInputs&) const = default;
};

class RayScene;

// How a bake runs (render/ground_occlusion_job.h runs it on a worker thread with these).
struct GroundOcclusionBakeControl {
    // Set: the bake stops at its next texel and returns an empty map.
    const std::atomic<bool>* cancel = nullptr;
    // Set: a new model's BVH build stops at its next node too (a new pose of the same model leaves
    // the build running, so the next bake reuses it).
    const std::atomic<bool>* cancelModel = nullptr;
    // After each finished row of texels, on whichever bake thread finished it (thread-safe, quick).
    std::function<void()> rowDone;
};

// The model's triangles under a BVH in model space (its instances applied, not its transform): built
// once per model, so that moving the model or the plane re-casts the rays without rebuilding it.
class GroundOcclusionBaker {
public:
    GroundOcclusionBaker();
    ~GroundOcclusionBaker();
    // Bakes the map (CPU, on the calling thread and std::thread::hardware_concurrency() - 1 more,
    // at most 8 in all; each texel is one thread's, so the map is the same bit for bit on any count).
    // An empty map when the model has no triangles, lies wholly below the plane, a transform is
    // degenerate (zero scale, non-finite), or `control.cancel` was set.
    GroundOcclusionMap bake(const GroundOcclusionInputs& inputs, const GroundOcclusionBakeControl& control = {});
    // Drops the BVH: the next bake builds it from the model it is given.
    void forgetModel();

private:
    const ModelData* m_model = nullptr;
    std::unique_ptr<RayScene> m_rays;
};

// The same, with a BVH of its own.
GroundOcclusionMap bakeGroundOcclusion(const GroundOcclusionInputs& inputs);

// The map at a world position, bilinear between texel centres, 0 outside: what the shader reads.
float sampleGroundOcclusion(const GroundOcclusionMap& map, const glm::vec3& worldPosition);

} // namespace lookbench::render
