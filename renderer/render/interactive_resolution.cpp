#include "render/interactive_resolution.h"

#include "display/display_pass.h"

#include <algorithm>
#include <cmath>

namespace lookbench::render {

void InteractiveResolution::recordReducedFrame(double ms, double scale)
{
    if (scale > 0.0)
        m_lastFullMs = ms / (scale * scale);
}

double InteractiveResolution::scaleFor(bool interacting) const
{
    if (!interacting || m_lastFullMs <= m_budgetMs || m_lastFullMs <= 0.0)
        return 1.0;
    const double scale = std::sqrt(std::max(m_budgetMs, 0.0) / m_lastFullMs);
    return std::clamp(std::floor(scale * 16.0) / 16.0, kMinScale, 15.0 / 16.0);
}

void renderReducedFrame(SceneRenderer& renderer, const SceneDescription& scene, const RenderTarget& target,
                        double scale, int* hdrWidth, int* hdrHeight)
{
    const int w = std::max(1, int(std::lround(target.width * scale)));
    const int h = std::max(1, int(std::lround(target.height * scale)));
    renderer.renderHdrOnly(scene, w, h, false);
    renderer.displayPass().drawPanes(renderer.hdrTexture(), target.framebuffer, target.width, target.height,
                                     comparePanes(scene));
    if (hdrWidth)
        *hdrWidth = w;
    if (hdrHeight)
        *hdrHeight = h;
}

} // namespace lookbench::render
