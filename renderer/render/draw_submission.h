#pragma once
// A frame's DrawList (render/draw_list.h) as GL draws: per draw a program, an object slot and a
// material slot (one per material in the frame), the slots uploaded once, then drawn with as few
// state changes as the order allows.

#include "render/draw_list.h"
#include "render/gpu_mesh.h"
#include "render/material_gpu.h"
#include "render/model_gpu.h"
#include "render/shadow_depth_variant.h"
#include "render/slot_buffer.h"

#include <functional>
#include <vector>

namespace lookbench::render {

class DrawSubmission {
public:
    struct Meshes {
        const GpuMesh* sphere = nullptr;
        const GpuMesh* plane = nullptr;
        const GpuMesh* gizmo = nullptr;
        const ModelGpu* model = nullptr; // required when the list draws the model
    };
    struct EditedMaterial {
        MaterialUniforms uniforms;
        const MaterialTextures* textures = nullptr;
    };
    using ProgramFor = std::function<GLuint(const ShaderKey&)>;

    // `modelMaterials`: the loaded model's material count (0 without one).
    void setModelMaterialCount(std::size_t modelMaterials);
    // Makes this frame's draws and uploads their uniforms. Programs come from `programFor`, also
    // for the culled draws' keys.
    void build(const DrawList& list, const Meshes& meshes, const EditedMaterial& edited, const ProgramFor& programFor);

    // Each returns the draw calls it issued; the caller has bound the frame's state.
    int drawOpaque() const { return drawAll(m_opaque); }
    int drawBlended() const { return drawAll(m_blended); }
    bool hasBlended() const { return !m_blended.empty(); }
    // The light's marker with `program`, when the list has one.
    int drawGizmo(GLuint program) const;
    // Shadow pass hook (render/shadow_pass.h): the list's shadow casters (in view or not) with the
    // caller's state, the opaque ones first on the plain depth program (no material), then the
    // alpha-tested ones, each with its variant's program, material slot and base colour map.
    int drawShadowCasters(const ShadowDepthProgramFor& programFor) const;

private:
    struct GpuDraw {
        const GpuMesh* mesh = nullptr;
        GLuint program = 0;
        int objectSlot = 0;
        int materialSlot = 0;
        const MaterialTextures* textures = nullptr;
        bool cullBackFaces = true;
        bool cullFrontFaces = false;
        bool frontFaceClockwise = false;
        unsigned shadowVariant = 0; // casters: render/shadow_depth_variant.h (0: opaque)
    };
    int drawAll(const std::vector<GpuDraw>& draws) const;

    SlotBuffer m_objects{sizeof(ObjectUniforms)};
    SlotBuffer m_materials{sizeof(MaterialUniforms)};
    std::vector<int> m_modelMaterialSlots; // per model material, glTF's default last (-1: none yet)
    std::vector<GpuDraw> m_opaque, m_blended, m_shadowCasters;
    const GpuMesh* m_gizmoMesh = nullptr;
    int m_gizmoSlot = -1;
};

} // namespace lookbench::render
