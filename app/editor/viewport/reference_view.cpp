#include "editor/viewport/reference_view.h"

#include "editor/viewport/reference_overlay.h"

#include <QAction>
#include <QActionGroup>
#include <QMetaObject>
#include <QWidget>

namespace lookbench::editor {

namespace {
// A reference frame adds samples to the rows that fit in this, so orbiting, the menus and Esc stay
// responsive even where a whole pass takes seconds (a big model on a software GPU).
constexpr double kFrameBudgetMs = 60.0;
} // namespace

ReferenceViewController::ReferenceViewController(QWidget* viewport)
    : QObject(viewport), m_overlay(new ReferenceOverlay(viewport)),
      m_referenceAction(new QAction(tr("Reference (&Monte Carlo)"), this)),
      m_differenceAction(new QAction(tr("&Difference vs reference"), this))
{
    m_referenceAction->setObjectName("referenceModeAction");
    m_referenceAction->setCheckable(true);
    m_referenceAction->setShortcut(QKeySequence(Qt::Key_R));
    m_referenceAction->setToolTip(tr("Render the environment lighting by per-pixel Monte Carlo sampling (no "
                                     "split-sum), accumulating over frames"));
    m_differenceAction->setObjectName("referenceDifferenceAction");
    m_differenceAction->setCheckable(true);
    m_differenceAction->setShortcut(QKeySequence(Qt::Key_D));
    m_differenceAction->setToolTip(tr("Heat map of the real-time image against the Monte Carlo reference"));
    auto* group = new QActionGroup(this);
    group->setExclusionPolicy(QActionGroup::ExclusionPolicy::ExclusiveOptional);
    group->addAction(m_referenceAction);
    group->addAction(m_differenceAction);
    connect(group, &QActionGroup::triggered, this, [this](QAction*) {
        setMode(m_referenceAction->isChecked()    ? ReferenceMode::Reference
                : m_differenceAction->isChecked() ? ReferenceMode::Difference
                                                  : ReferenceMode::Off);
    });
}

ReferenceViewController::~ReferenceViewController() = default;

void ReferenceViewController::setMode(ReferenceMode mode)
{
    m_referenceAction->setChecked(mode == ReferenceMode::Reference);
    m_differenceAction->setChecked(mode == ReferenceMode::Difference);
    if (mode == m_mode)
        return;
    m_mode = mode;
    if (m_renderer)
        m_renderer->setSettings(effectiveSettings());
    syncOverlay();
    emit modeChanged(mode);
}

void ReferenceViewController::setSettings(const ReferenceSettings& settings)
{
    m_settings = settings;
    if (m_renderer)
        m_renderer->setSettings(effectiveSettings());
    syncOverlay();
}

ReferenceSettings ReferenceViewController::effectiveSettings() const
{
    ReferenceSettings s = m_settings;
    s.frameBudgetMs = kFrameBudgetMs;
    s.view = m_mode == ReferenceMode::Difference ? ReferenceView::Difference : ReferenceView::Reference;
    return s;
}

ReferenceStats ReferenceViewController::stats() const
{
    return m_renderer ? m_renderer->stats() : ReferenceStats{};
}

void ReferenceViewController::create(ShaderLibrary& shaders, SceneRenderer& renderer)
{
    m_renderer = std::make_unique<ReferenceRenderer>(shaders, renderer);
    m_renderer->setSettings(effectiveSettings());
    // Called on the BVH's build thread; release() joins it, and a queued call still pending when this
    // controller goes is dropped with its context object.
    m_renderer->setBackgroundRays(
        [this] { QMetaObject::invokeMethod(this, [this] { emit frameWanted(); }, Qt::QueuedConnection); });
}

void ReferenceViewController::release()
{
    m_renderer.reset();
}

glm::vec3 ReferenceViewController::readTexel(int x, int rowFromTop) const
{
    return m_renderer ? m_renderer->readReferenceTexel(x, rowFromTop) : glm::vec3(0.0f);
}

bool ReferenceViewController::render(const SceneDescription& scene, const RenderTarget& target)
{
    if (!m_renderer)
        return false;
    const ReferenceStats before = m_renderer->stats();
    m_renderer->render(scene, target);
    syncOverlay();
    const ReferenceStats& s = m_renderer->stats();
    // Every frame that added samples (or restarted) changes the run time.
    if (s.totalMs != before.totalMs || s.samplesPerPixel != before.samplesPerPixel ||
        s.buildingModelRays != before.buildingModelRays)
        emit statsChanged(s);
    return m_renderer->wantsMoreFrames(scene, target.width, target.height);
}

void ReferenceViewController::syncOverlay()
{
    m_overlay->sync(active(), stats(), effectiveSettings());
}

} // namespace lookbench::editor
