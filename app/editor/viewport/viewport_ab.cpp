// The viewport's A/B comparison: which frame paintGL and the off-screen renders draw, and the two
// labels over it (the snapshot itself is editor/viewport/ab_snapshot.h, the drawing
// render/ab_comparison.h).
// The renderer headers bring in libepoxy, which must precede every Qt OpenGL header.
#include "render/ab_comparison.h"
#include "render/scene_renderer.h"

#include "editor/viewport/viewport_widget.h"

#include "editor/document/scene_document.h"
#include "editor/viewport/ab_snapshot.h"
#include "editor/viewport/compare_overlay.h"

namespace lookbench::editor {

bool ViewportWidget::abActive() const
{
    return m_ab->active() && m_renderer != nullptr;
}

int ViewportWidget::abFramesOfA() const
{
    return m_abRenderer ? m_abRenderer->framesOfA() : 0;
}

void ViewportWidget::renderScene(const SceneDescription& b, const RenderTarget& target)
{
    if (!abActive()) {
        m_renderer->render(b, target);
        return;
    }
    if (!m_abRenderer) {
        m_abRenderer = std::make_unique<AbComparison>(*m_shaders);
        if (m_ocio)
            m_abRenderer->setOcioConfig(m_ocio);
    }
    m_abRenderer->setEnvironmentA(m_ab->maps());
    m_abRenderer->setModel(m_model);
    // In a wipe, B's side shows the wipe's right-pane display settings; otherwise both sides the look's.
    const DisplaySettings& displayB =
        b.compare.mode == CompareView::Mode::Wipe ? b.compare.otherPanes[0] : b.display;
    m_abRenderer->render(m_ab->sceneA(b), *m_renderer, b, displayB, b.compare.divider, target);
}

void ViewportWidget::refreshAbOverlay()
{
    if (m_ab->active())
        m_compareOverlay->setAb(true, m_ab->labelA(), m_ab->labelB());
    else
        m_compareOverlay->setAb(false);
    m_compareOverlay->sync(m_document->scene());
}

} // namespace lookbench::editor
