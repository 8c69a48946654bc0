// ViewportWidget and the renderer's background work (issue 22: the model's ground occlusion bake on a
// worker thread): the worker's notes reach the UI thread as queued calls, which report progress and
// draw the frame that uploads a finished map; exports wait for it (ForegroundWork). Split from
// viewport_widget.cpp to keep each file to one job.
// The renderer headers bring in libepoxy, which must precede every Qt OpenGL header.
#include "render/scene_renderer.h"

#include "editor/viewport/viewport_widget.h"

#include <QMetaObject>

#include <cmath>

namespace lookbench::editor {

void ViewportWidget::startBackgroundWork()
{
    m_renderer->setBackgroundWork(true);
    // Called on the bake thread; the renderer's destructor joins it before this widget goes, and a
    // queued call still pending then is dropped with its context object (this).
    m_renderer->setBackgroundListener([this] {
        std::function<void()> hook;
        {
            std::lock_guard lock(m_noteHookMutex);
            hook = m_backgroundNoteHook;
        }
        if (hook)
            hook();
        QMetaObject::invokeMethod(this, [this] { onBackgroundWork(); }, Qt::QueuedConnection);
    });
}

void ViewportWidget::setBackgroundNoteHook(std::function<void()> hook)
{
    std::lock_guard lock(m_noteHookMutex);
    m_backgroundNoteHook = std::move(hook);
}

BackgroundWorkStatus ViewportWidget::backgroundWork() const
{
    return m_renderer ? m_renderer->backgroundWorkStatus() : BackgroundWorkStatus{};
}

void ViewportWidget::onBackgroundWork()
{
    if (!m_renderer)
        return;
    const BackgroundWorkStatus s = m_renderer->backgroundWorkStatus();
    if (s.ready)
        update(); // the frame that uploads the map (render on demand: nothing else asks for one)
    const int percent = s.running ? int(std::floor(s.fraction * 100.0f)) : -1;
    if (percent == m_backgroundPercent)
        return;
    m_backgroundPercent = percent;
    emit backgroundProgress(percent >= 0 ? tr("Contact shadow: baking %1 %").arg(percent)
                                         : tr("Contact shadow baked in %1 s").arg(s.lastGroundOcclusionMs * 1e-3, 0, 'f', 2),
                            percent);
}

ViewportWidget::ForegroundWork::ForegroundWork(ViewportWidget& viewport) : m_viewport(viewport)
{
    if (++m_viewport.m_foregroundDepth == 1 && m_viewport.m_renderer)
        m_viewport.m_renderer->setBackgroundWork(false);
}

ViewportWidget::ForegroundWork::~ForegroundWork()
{
    if (--m_viewport.m_foregroundDepth == 0 && m_viewport.m_renderer)
        m_viewport.m_renderer->setBackgroundWork(true);
}

} // namespace lookbench::editor
