// ViewportWidget's tools beside navigation: the interaction window of the interactive resolution,
// auto-rotate and the pixel probe (viewport_widget.h describes them). Split from viewport_widget.cpp to
// keep each file to one job.
// The renderer headers bring in libepoxy, which must precede every Qt OpenGL header.
#include "render/ab_comparison.h"
#include "render/offscreen_frame.h"
#include "render/interactive_resolution.h"
#include "render/scene_renderer.h"

#include "editor/viewport/reference_view.h"
#include "editor/viewport/viewport_widget.h"

#include "editor/document/scene_document.h"
#include "scene/camera.h"

#include <algorithm>
#include <cmath>

namespace lookbench::editor {

void ViewportWidget::noteInput()
{
    // A change while the last one's window is still open continues an interaction; a lone edit is
    // not one and is drawn whole. Input queues up while a slow frame draws, so the window is the
    // settle time plus the last frame's time.
    m_interacting = m_settleTimer.isActive();
    m_settleTimer.start(render::InteractiveResolution::kSettleMs + int(std::ceil(m_lastFrameMs)));
}

void ViewportWidget::onSettled()
{
    m_interacting = false;
    // The one full frame (full resolution, the sampled specular lobe if asked); then nothing until the
    // next change.
    if (m_lastFrameScale < 1.0 || (m_document->scene().options.sampledSpecular && !m_lastFrameSampled))
        update();
}

void ViewportWidget::autoRotateStep()
{
    const double seconds = double(m_autoRotateClock.restart()) * 1e-3;
    Camera c = m_document->scene().camera;
    // Time-based, so a slow frame does not slow the turn down.
    orbit(c, float(std::min(seconds, 0.25)) * kAutoRotateDegreesPerSecond, 0.0f);
    m_document->setCamera(c);
}

ProbeReading ViewportWidget::probeAt(QPointF pos)
{
    const DisplaySettings& display = m_document->scene().display;
    if (!m_renderer || m_hdrWidth <= 0 || width() <= 0 || height() <= 0)
        return probeReading(glm::vec3(0.0f), display);
    // The HDR frame may be smaller than the widget (a reduced frame): scale the position into it.
    const int x = std::clamp(int(pos.x() * m_hdrWidth / width()), 0, m_hdrWidth - 1);
    const int y = std::clamp(int(pos.y() * m_hdrHeight / height()), 0, m_hdrHeight - 1);
    makeCurrent();
    // In the reference mode the shown image is the running mean, not the last frame's estimate;
    // in A/B, left of the divider the pixel is A's frame's.
    const bool sideA = m_abRenderer && abActive() && pos.x() < m_document->scene().compare.divider * width();
    const GLuint frame = sideA ? m_abRenderer->rendererA().hdrTexture() : m_renderer->hdrTexture();
    const glm::vec3 value = m_reference->active() ? m_reference->readTexel(x, y)
                                                  : render::readTexel(frame, x, y, m_hdrWidth, m_hdrHeight);
    doneCurrent();
    return probeReading(value, display);
}

void ViewportWidget::showProbe()
{
    if (!m_renderer)
        return;
    const qreal dpr = devicePixelRatioF();
    m_probe->showReading(probeText(probeAt(m_probePos), int(m_probePos.x() * dpr), int(m_probePos.y() * dpr)));
}

void ViewportWidget::leaveEvent(QEvent* event)
{
    m_probeTimer.stop();
    m_probe->hide();
    QOpenGLWidget::leaveEvent(event);
}

} // namespace lookbench::editor
