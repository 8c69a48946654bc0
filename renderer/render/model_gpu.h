#pragma once
// A loaded glTF model on the GPU: one GpuMesh per primitive, one GL texture per sampled glTF texture
// (with the file's sampler state and sRGB decoding for colour slots), and each ModelMaterial turned
// into the same uniforms / texture set / permutation bits the edited material uses. Per slot: its
// UV set (TEXCOORD_0 / _1) and KHR_texture_transform (offset, rotation, scale); occlusion from its own
// texture unless it shares the metallicRoughness image and UVs (then one ORM fetch). Materials whose
// slots all use TEXCOORD_0 with one scale + offset keep the plain permutation (no per-slot UVs).

#include "gltf/model_data.h"
#include "render/material_gpu.h"
#include "render/gpu_mesh.h"

#include <string>
#include <vector>

namespace lookbench::render {

class ModelGpu {
public:
    struct Material {
        lookbench::Material material;  // factors (texture paths stay empty)
        MaterialUniforms uniforms;
        MaterialTextures textures;
        AlphaMode alphaMode = AlphaMode::Opaque;
        bool doubleSided = false;
    };

    explicit ModelGpu(const ModelData& model);

    const GpuMesh& mesh(int primitive) const { return m_meshes[size_t(primitive)]; }
    // -1 (glTF's default material) and out-of-range indices give the default material.
    const Material& material(int index) const;
    std::size_t gpuBytes() const { return m_bytes; }
    // Parts of the model that could not be represented (once each).
    std::vector<std::string> takeErrors();

private:
    std::vector<GpuMesh> m_meshes;
    std::vector<gl::Texture> m_textures;
    gl::Texture m_white; // 1x1, bound in place of empty lobe factor slots
    std::vector<Material> m_materials;
    Material m_default;
    std::size_t m_bytes = 0;
    std::vector<std::string> m_errors;
};

} // namespace lookbench::render
