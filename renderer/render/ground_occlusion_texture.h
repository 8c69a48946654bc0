#pragma once
// The model's ground occlusion map (render/ground_occlusion.h) on the GPU, for the plane's programs
// with USE_MODEL_OCCLUSION (shaders/pbr/model_occlusion.glsl): an R16F texture on kUnitGroundOcclusion (bilinear,
// border 0) and its world-to-map matrix in the ModelOcclusion UBO at binding 7. Re-baked only when the
// model, its transform or the plane's changes: a steady frame pays one texture tap on the ground.

#include "gl/gl_objects.h"
#include "render/gpu_uniforms.h"
#include "render/ground_occlusion.h"

#include <optional>

namespace lookbench::render {

constexpr unsigned kModelOcclusionBinding = 7;

// Whether a draw of `list` reads the map (the plane, with contact occlusion and a model shown).
struct DrawList;
bool drawsModelOcclusion(const DrawList& list);

class GroundOcclusionTexture {
public:
    GroundOcclusionTexture();
    // Bakes and uploads the map unless `inputs` are those of the current one.
    void update(const GroundOcclusionInputs& inputs);
    // Forgets the map and the BVH (a new model at the old one's address must bake again).
    void invalidate()
    {
        m_inputs.reset();
        m_baker.forgetModel();
    }
    void bind() const;
    const GroundOcclusionMap& map() const { return m_map; }
    int bakes() const { return m_bakes; }

private:
    std::optional<GroundOcclusionInputs> m_inputs;
    GroundOcclusionBaker m_baker; // keeps the model's BVH while only a pose changes
    GroundOcclusionMap m_map;
    gl::Texture m_texture;
    gl::Sampler m_sampler = gl::createSampler();
    gl::Buffer m_uniforms = gl::createBuffer();
    int m_bakes = 0;
};

} // namespace lookbench::render
