#pragma once
// What one frame draws, decided in plain C++ (no GL; tests/renderer/test_draw_list.cpp builds it
// without a context): the opaque and blended draws of the sphere, the plane and the model's
// instances with their permutation, transform and face state, the light's marker, what frustum
// culling dropped and the coverage rectangle. SceneRenderer turns it into programs, uniform slots
// and GL calls.

#include "geometry/mesh_bounds.h"
#include "gltf/model_data.h"
#include "render/gpu_uniforms.h"
#include "render/shader_key.h"
#include "scene/scene_description.h"
#include "scene/screen_bounds.h"

#include <optional>
#include <vector>

namespace lookbench::render {

// A model material as the draw list needs it: its permutation bits (render/material_gpu.h
// materialKey() of an empty scene key) and the state that sorts and culls its draws.
struct DrawMaterial {
    ShaderKey features;
    AlphaMode alphaMode = AlphaMode::Opaque;
    bool doubleSided = false;
};

// The meshes a frame can draw, by their bounds.
struct DrawSources {
    MeshBounds sphere, plane, gizmo;
    const ModelData* model = nullptr; // nullptr: no model loaded
    std::vector<MeshBounds> primitives;       // per ModelData::primitives
    std::vector<DrawMaterial> modelMaterials; // per ModelData::materials
    DrawMaterial defaultMaterial;             // glTF's default material (index -1 or out of range)
    const DrawMaterial& material(int index) const;
};

enum class DrawMesh { Sphere, Plane, ModelPrimitive };

struct DrawItem {
    DrawMesh mesh = DrawMesh::Sphere;
    int primitive = -1;     // DrawMesh::ModelPrimitive: index into ModelData::primitives
    int modelMaterial = -1; // the model's own material (ModelPrimitive::material); unused when edited
    bool editedMaterial = true; // shaded with the scene's material, not the model's own
    ShaderKey key;          // scene + material features, HAS_VERTEX_TANGENTS from the mesh
    ObjectUniforms object;
    bool cullBackFaces = true;
    bool cullFrontFaces = false;     // instead of the back faces: a blended sphere's inside, drawn first
    bool frontFaceClockwise = false; // a mirroring transform turns counter-clockwise triangles clockwise
    float blendDistance = 0.0f;      // blended draws: eye to the world bounds' centre, sorted far to near
};

// What casts the lights' shadows: everything but the ground plane; masked and blended draws through
// their alpha test in the depth pass (render/shadow_depth_variant.h).
inline bool castsShadow(const DrawItem& item)
{
    return item.mesh != DrawMesh::Plane;
}

struct DrawList {
    std::vector<DrawItem> opaque;
    std::vector<DrawItem> blended;          // back to front
    // The casters whether or not the view culled them: a shadow in view may come from an object
    // outside it, and every tile of an export must see the same casters. Blended objects cast too
    // (once each: the blended sphere's inside pass is not a caster).
    std::vector<DrawItem> shadowCasters;
    std::vector<ShaderKey> culled;          // keys of draws outside the frustum: their programs are made anyway
    std::optional<ObjectUniforms> gizmo;    // the light's marker, when the light is on
    PixelRect coverage;                     // what the draws can touch (the whole viewport when bounds are off)
    ShaderKey shownKey;                     // the main material's permutation (sphere, else plane), for the UI
};

// The scene's part of every PBR key: USE_IBL, USE_PUNCTUAL_LIGHT and USE_MULTISCATTER.
ShaderKey sceneFeatures(const SceneDescription& scene, bool environmentValid);
// Extra point lights the frame lights with (the enabled ones, at most kMaxExtraPointLights).
int enabledExtraLights(const SceneDescription& scene);

// `frame` gives the camera (view, projection, position) of a width x height frame; `editedFeatures`
// the edited material's bits (materialKey() of an empty scene key). coverageBounds false: the
// coverage is the whole viewport. `list` is refilled in place, so a steady scene allocates nothing.
void buildDrawList(const SceneDescription& scene, const FrameUniforms& frame, int width, int height,
                   ShaderKey sceneKey, ShaderKey editedFeatures, const DrawSources& sources, bool coverageBounds,
                   DrawList& list);

} // namespace lookbench::render
