#pragma once
// The model's ground occlusion map (render/ground_occlusion.h) on the GPU, for the plane's programs
// with USE_MODEL_OCCLUSION (shaders/pbr/model_occlusion.glsl): an R16F texture on kUnitGroundOcclusion (bilinear,
// border 0) and its world-to-map matrix in the ModelOcclusion UBO at binding 7. Re-baked only when the
// model, its transform or the plane's changes: a steady frame pays one texture tap on the ground.
//
// The rays are cast on a worker thread (render/ground_occlusion_job.h); the map is uploaded here, on
// the GL thread, by the first frame after it is baked. In the foreground (the default: headless
// renders, exports) update() waits for it, so the frame shows the map of its own pose. In the
// background (the editor) a frame never waits: until the new map lands it shows the previous pose's,
// carried along the plane by the model's move (exact for a slide over the ground, the common drag,
// which only shifts the map; a turn, lift or scale shows the old footprint for the bake's length).
// A new model shows no map until its own is baked (the old model's would be the wrong shape).

#include "gl/gl_objects.h"
#include "render/gpu_uniforms.h"
#include "render/ground_occlusion_job.h"

#include <optional>

namespace lookbench::render {

constexpr unsigned kModelOcclusionBinding = 7;

// Whether a draw of `list` reads the map (the plane, with contact occlusion and a model shown).
struct DrawList;
bool drawsModelOcclusion(const DrawList& list);

class GroundOcclusionTexture {
public:
    GroundOcclusionTexture();
    // Asks for the map of `inputs` (inputs.model is model.get()) unless it is the one asked for last,
    // uploads a baked one, and (in the background) sets the matrix that carries the shown map along.
    void update(std::shared_ptr<const ModelData> model, const GroundOcclusionInputs& inputs);
    void setBackground(bool background) { m_background = background; }
    void setListener(GroundOcclusionJob::Listener listener) { m_job.setListener(std::move(listener)); }
    // Forgets the map and the BVH (a new model at the old one's address must bake again).
    void invalidate();
    void bind() const;
    // The map on the GPU now (in the background, possibly an earlier pose's) and the inputs it was baked from.
    const GroundOcclusionMap& map() const { return m_map; }
    const std::optional<GroundOcclusionInputs>& shownInputs() const { return m_shown; }
    int bakes() const { return m_bakes; } // maps uploaded
    GroundOcclusionJob::Status status() const { return m_job.status(); }

private:
    void upload(GroundOcclusionJob::Result result);
    void writeMatrix(const glm::mat4& uvFromWorld);

    GroundOcclusionJob m_job;
    bool m_background = false;
    bool m_cleared = false; // invalidate() ran: the next update() shows no map until the new one
    std::optional<GroundOcclusionInputs> m_requested; // asked of the job last
    std::optional<GroundOcclusionInputs> m_shown;     // what m_map was baked from
    GroundOcclusionMap m_map;
    glm::mat4 m_matrix{0.0f}; // in the UBO now
    gl::Texture m_texture;
    gl::Sampler m_sampler = gl::createSampler();
    gl::Buffer m_uniforms = gl::createBuffer();
    int m_bakes = 0;
};

} // namespace lookbench::render
