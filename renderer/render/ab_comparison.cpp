#include "render/ab_comparison.h"

#include "display/display_pass.h"

#include <algorithm>
#include <utility>

namespace lookbench {
namespace {
// One whole frame per side: the tonemapper comparison's panes do not apply inside an A/B side.
SceneDescription wholeFrame(SceneDescription scene)
{
    scene.compare = CompareView{};
    return scene;
}

// What A's scene-linear frame depends on: not the display settings (the display pass applies them
// after it), so an exposure or tonemapper change redraws no scene either.
SceneDescription frameKey(SceneDescription scene)
{
    scene.display = DisplaySettings{};
    return scene;
}
} // namespace

AbComparison::AbComparison(ShaderLibrary& shaders) : m_a(shaders) {}

AbComparison::~AbComparison() = default;

void AbComparison::setEnvironmentA(std::shared_ptr<const EnvironmentMaps> environment)
{
    if (environment != m_a.environment())
        m_a.setEnvironment(std::move(environment)); // changes m_a.resourceGeneration(): A is drawn again
}

void AbComparison::setModel(std::shared_ptr<const ModelData> model)
{
    if (model != m_a.model())
        m_a.setModel(std::move(model));
}

void AbComparison::setOcioConfig(std::shared_ptr<const OcioConfig> config)
{
    m_a.setOcioConfig(std::move(config));
}

void AbComparison::render(const SceneDescription& sceneA, SceneRenderer& rendererB, const SceneDescription& sceneB,
                          const DisplaySettings& displayB, float divider, const RenderTarget& target)
{
    const SceneDescription a = wholeFrame(sceneA);
    const SceneDescription key = frameKey(a);
    const bool stale = !m_drawnA || !(*m_drawnA == key) || m_drawnWidth != target.width ||
                       m_drawnHeight != target.height || m_drawnGeneration != m_a.resourceGeneration();
    if (stale) {
        m_a.renderHdrOnly(a, target.width, target.height, false);
        m_drawnA = key;
        m_drawnWidth = target.width;
        m_drawnHeight = target.height;
        m_drawnGeneration = m_a.resourceGeneration();
        ++m_framesOfA;
    }
    rendererB.renderHdrOnly(wholeFrame(sceneB), target.width, target.height, false);
    const std::vector<DisplayPane> panes = wipePanes(a.display, displayB, std::clamp(divider, 0.0f, 1.0f));
    DisplayPass& display = rendererB.displayPass();
    display.drawPanes(m_a.hdrTexture(), target.framebuffer, target.width, target.height, {panes[0]});
    display.drawPanes(rendererB.hdrTexture(), target.framebuffer, target.width, target.height, {panes[1]});
}

} // namespace lookbench
