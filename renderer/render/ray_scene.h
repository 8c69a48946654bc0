#pragma once
// The scene as rays see it (issue 22): the preview sphere and the ground plane as exact analytic
// shapes under their transforms, and the model's triangles under a BVH (geometry/bvh.h) in model
// space (ModelRays), which rays enter through the model's inverse transform: a move of the model
// re-uses the BVH (a ray's t stays the world distance, as the transform is affine). Plain C++: the AOVs (render/aov_image.h) are cast against it, the tests use it as
// the CPU twin of shaders/reference/scene_rays.glsl, and ReferenceRenderer uploads gpuData().
//
// Occlusion rules shared with the GLSL: a ray whose origin lies on (or inside) the sphere ignores the
// sphere (a convex surface cannot shadow itself above its tangent plane, and the rasterised sphere is a
// tessellation up to 1.2e-3 R inside the exact one); the plane and the triangles need t > tMin.

#include "geometry/bvh.h"
#include "gltf/model_data.h"
#include "scene/scene_description.h"

#include <glm/glm.hpp>

#include <memory>
#include <optional>
#include <vector>

namespace lookbench::render {

enum class RayObject { Sphere, Plane, Model };

struct RaySceneHit {
    float t = 0.0f;
    RayObject object = RayObject::Sphere;
    glm::vec3 position{0.0f};
    glm::vec3 normal{0.0f};   // world shading normal: analytic on the sphere and plane, interpolated vertex normals on the model
    glm::vec3 baseColor{0.0f}; // base colour factor of the material there (maps are not sampled)
};

// std140 mirror of ReferenceScene in scene_rays.glsl (UBO binding 4).
struct RaySceneUniforms {
    glm::mat4 sphereFromWorld{1.0f};
    glm::mat4 planeFromWorld{1.0f};
    glm::uvec4 shapes{0u};      // x: sphere shown, y: plane shown, z: BVH node count (0: no triangles)
    glm::vec4 ray{0.0f};        // x: origin offset along the geometric normal, y: tMin (world units)
    glm::mat4 modelFromWorld{1.0f}; // into the BVH's (model) space
};
static_assert(sizeof(RaySceneUniforms) == 3 * 64 + 2 * 16);

// The model's triangles as rays see them, in model space (its instances applied, not its transform):
// built once per model; ReferenceRenderer keeps it (and its upload) while the model only moves.
struct ModelRays {
    TriangleBvh bvh;
    std::vector<glm::vec3> normals;   // three per input triangle (model space)
    std::vector<glm::vec3> ownColors; // one per input triangle: its material's base colour factor
    glm::vec3 lo{0.0f}, hi{0.0f};     // model-space bounds of the triangles (empty bvh: unused)
};
// `cancel` (may be null), once set, stops the build soon and makes it return null.
std::shared_ptr<const ModelRays> buildModelRays(const ModelData& model, const std::atomic<bool>* cancel = nullptr);
// How many buildModelRays calls this process made (the tests count BVH builds with it).
int modelRaysBuilt();

class RayScene {
public:
    RayScene() = default;
    // What `scene` shows: the sphere, the plane, and `model` (may be null) under its transform when shown.
    RayScene(const SceneDescription& scene, const ModelData* model);
    // The same with the model's rays built already (null: no model).
    RayScene(const SceneDescription& scene, std::shared_ptr<const ModelRays> model);

    std::optional<RaySceneHit> closestHit(const glm::vec3& origin, const glm::vec3& direction, float tMax) const;
    // Whether anything blocks origin + t direction for tMin < t < tMax (direction unit length).
    bool occluded(const glm::vec3& origin, const glm::vec3& direction, float tMax) const;

    // The model's BVH, in model space (empty without a model).
    const TriangleBvh& bvh() const;
    RaySceneUniforms uniforms() const;
    // For the GPU: two vec4 per node, three per triangle (a, b, c; w unused), in BVH order.
    std::vector<glm::vec4> packedNodes() const;
    std::vector<glm::vec4> packedTriangles() const;
    // Offsets for rays leaving a surface, scaled to the scene's extent.
    float originOffset() const { return m_originOffset; }
    float tMin() const { return m_tMin; }

private:
    std::optional<float> sphereHit(const glm::vec3& origin, const glm::vec3& direction, float tMax) const;
    std::optional<float> planeHit(const glm::vec3& origin, const glm::vec3& direction, float tMax) const;

    bool m_sphere = false, m_plane = false;
    glm::mat4 m_sphereToWorld{1.0f}, m_sphereFromWorld{1.0f};
    glm::mat4 m_planeToWorld{1.0f}, m_planeFromWorld{1.0f};
    glm::vec3 m_sphereColor{0.0f};
    std::shared_ptr<const ModelRays> m_model; // null: no model shown
    glm::mat4 m_modelToWorld{1.0f}, m_modelFromWorld{1.0f};
    glm::mat3 m_modelNormals{1.0f};
    bool m_modelMoved = false; // a transform other than identity (rays are then moved into model space)
    bool m_modelInEditedMaterial = false;
    float m_originOffset = 1e-4f, m_tMin = 1e-5f;
};

} // namespace lookbench::render
