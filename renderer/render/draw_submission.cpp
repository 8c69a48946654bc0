#include "render/draw_submission.h"


#include <algorithm>

namespace lookbench::render {

void DrawSubmission::setModelMaterialCount(std::size_t modelMaterials)
{
    m_modelMaterialSlots.assign(modelMaterials + 1, -1);
}

void DrawSubmission::build(const DrawList& list, const Meshes& meshes, const EditedMaterial& edited,
                           const ProgramFor& programFor)
{
    m_objects.begin();
    m_materials.begin();
    const int editedSlot = m_materials.add(&edited.uniforms);
    // Programs are made even for culled draws, so turning the camera never compiles mid-drag.
    for (const ShaderKey& k : list.culled)
        programFor(k);
    std::fill(m_modelMaterialSlots.begin(), m_modelMaterialSlots.end(), -1);
    const auto toGpu = [&](const DrawItem& item) {
        GpuDraw d;
        d.program = programFor(item.key);
        d.mesh = item.mesh == DrawMesh::Sphere  ? meshes.sphere
                 : item.mesh == DrawMesh::Plane ? meshes.plane
                                                : &meshes.model->mesh(item.primitive);
        d.objectSlot = m_objects.add(&item.object);
        if (item.editedMaterial) {
            d.materialSlot = editedSlot;
            d.textures = edited.textures;
        } else {
            const ModelGpu::Material& mat = meshes.model->material(item.modelMaterial);
            // Index -1 and out-of-range indices are glTF's default material, the last slot.
            const bool inRange = item.modelMaterial >= 0 && std::size_t(item.modelMaterial) + 1 < m_modelMaterialSlots.size();
            int& slot = m_modelMaterialSlots[inRange ? std::size_t(item.modelMaterial) : m_modelMaterialSlots.size() - 1];
            if (slot < 0)
                slot = m_materials.add(&mat.uniforms);
            d.materialSlot = slot;
            d.textures = &mat.textures;
        }
        d.cullBackFaces = item.cullBackFaces;
        d.cullFrontFaces = item.cullFrontFaces;
        d.frontFaceClockwise = item.frontFaceClockwise;
        return d;
    };
    m_opaque.clear();
    m_blended.clear();
    m_shadowCasters.clear();
    for (const DrawItem& item : list.opaque)
        m_opaque.push_back(toGpu(item));
    for (const DrawItem& item : list.blended)
        m_blended.push_back(toGpu(item));
    for (const DrawItem& item : list.shadowCasters) {
        m_shadowCasters.push_back(toGpu(item));
        m_shadowCasters.back().shadowVariant = shadowDepthVariant(item.key);
    }
    // Opaque casters first, all on one program; the alpha-tested ones grouped by variant after them.
    std::stable_sort(m_shadowCasters.begin(), m_shadowCasters.end(),
                     [](const GpuDraw& a, const GpuDraw& b) { return a.shadowVariant < b.shadowVariant; });
    m_gizmoMesh = meshes.gizmo;
    m_gizmoSlot = list.gizmo ? m_objects.add(&*list.gizmo) : -1;
    m_objects.upload();
    m_materials.upload();
}

int DrawSubmission::drawGizmo(GLuint program) const
{
    if (m_gizmoSlot < 0 || !m_gizmoMesh)
        return 0;
    glUseProgram(program);
    m_objects.bind(kObjectUniformBinding, m_gizmoSlot);
    glEnable(GL_CULL_FACE);
    m_gizmoMesh->draw();
    return 1;
}

int DrawSubmission::drawShadowCasters(const ShadowDepthProgramFor& programFor) const
{
    int calls = 0;
    unsigned boundVariant = kShadowDepthVariantCount; // none yet
    for (const GpuDraw& d : m_shadowCasters) {
        if (d.shadowVariant != boundVariant) {
            glUseProgram(programFor(d.shadowVariant));
            boundVariant = d.shadowVariant;
        }
        if (d.shadowVariant != 0) {
            // The opacity: the material's factor and cutoff, and its base colour map when it has one.
            m_materials.bind(kMaterialUniformBinding, d.materialSlot);
            if ((d.shadowVariant & kShadowBaseColorMap) && d.textures)
                glBindTextureUnit(kUnitBaseColor, (*d.textures)[TextureSlot::BaseColor]);
        }
        m_objects.bind(kObjectUniformBinding, d.objectSlot);
        d.mesh->draw();
        ++calls;
    }
    return calls;
}

int DrawSubmission::drawAll(const std::vector<GpuDraw>& draws) const
{
    GLuint boundProgram = 0;
    const MaterialTextures* boundTextures = nullptr;
    int boundMaterial = -1;
    for (const GpuDraw& d : draws) {
        if (d.program != boundProgram) {
            glUseProgram(d.program);
            boundProgram = d.program;
        }
        if (d.textures != boundTextures) {
            bindMaterialTextures(*d.textures);
            boundTextures = d.textures;
        }
        if (d.materialSlot != boundMaterial) {
            m_materials.bind(kMaterialUniformBinding, d.materialSlot);
            boundMaterial = d.materialSlot;
        }
        m_objects.bind(kObjectUniformBinding, d.objectSlot);
        if (d.cullBackFaces || d.cullFrontFaces)
            glEnable(GL_CULL_FACE);
        else
            glDisable(GL_CULL_FACE);
        glCullFace(d.cullFrontFaces ? GL_FRONT : GL_BACK);
        glFrontFace(d.frontFaceClockwise ? GL_CW : GL_CCW);
        d.mesh->draw();
    }
    glFrontFace(GL_CCW);
    glCullFace(GL_BACK);
    return int(draws.size());
}

} // namespace lookbench::render
