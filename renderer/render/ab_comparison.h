#pragma once
// Two looks side by side (issue 19: compare two materials and two HDRIs): scene A, a snapshot with its
// own material and environment, left of the divider; scene B, the document, right of it. Each side is
// a whole scene-linear frame of its own scene, and the display pass shows the part of each on its side
// of the divider (target pixels left of it from A's frame, right of it from B's). A has a renderer of
// its own that keeps its programs, its textures, its environment and its last frame: A is drawn again
// only when its scene (camera included), its environment, the model or the size changes, so editing B
// or moving the divider never redraws A, and nothing is baked for A after the snapshot.

#include "render/scene_renderer.h"

#include <memory>
#include <optional>

namespace lookbench {

class AbComparison {
public:
    explicit AbComparison(ShaderLibrary& shaders);
    ~AbComparison();
    AbComparison(const AbComparison&) = delete;
    AbComparison& operator=(const AbComparison&) = delete;

    void setEnvironmentA(std::shared_ptr<const EnvironmentMaps> environment);
    void setModel(std::shared_ptr<const ModelData> model); // the same model on both sides
    void setOcioConfig(std::shared_ptr<const OcioConfig> config);

    // Draws A | B into `target` (a current GL context is required): A's frame when it is stale, B's frame
    // with `rendererB` (its environment and model are the caller's), then A's display settings on the
    // left of `divider` (a fraction of the width) and `displayB` on the right. The comparison settings
    // of both scenes are ignored (each side is one whole frame).
    void render(const SceneDescription& sceneA, SceneRenderer& rendererB, const SceneDescription& sceneB,
                const DisplaySettings& displayB, float divider, const RenderTarget& target);

    int framesOfA() const { return m_framesOfA; } // how often A's scene was drawn (tests)
    SceneRenderer& rendererA() { return m_a; }    // A's last frame (its HDR texture) and texture errors

private:
    SceneRenderer m_a;
    std::optional<SceneDescription> m_drawnA; // what A's frame shows, and at what size
    int m_drawnWidth = 0, m_drawnHeight = 0;
    std::uint64_t m_drawnGeneration = 0;
    int m_framesOfA = 0;
};

} // namespace lookbench
