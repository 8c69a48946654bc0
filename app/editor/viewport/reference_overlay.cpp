#include "editor/viewport/reference_overlay.h"

#include "math/reference_heatmap.h"

#include <QLabel>
#include <QLinearGradient>
#include <QPainter>

namespace lookbench::editor {
namespace {
constexpr int kMargin = 8;
constexpr int kBarHeight = 14;
constexpr int kGradientStops = 24; // the map is piecewise linear in 3 segments per side: 24 stops trace it
} // namespace

QString referenceStatsText(const ReferenceStats& stats, const ReferenceSettings& settings)
{
    if (stats.buildingModelRays)
        return QObject::tr("Reference  building the model's ray hierarchy (BVH)...  the real-time frame meanwhile");
    // Before the first pass ends there is no difference to measure yet, and rows it has not reached
    // still show the real-time frame.
    if (stats.samplesPerPixel == 0 && stats.passProgress > 0.0)
        return QObject::tr("Reference  first pass %1 %   %2 ms/frame   %3 s   (rows below it: the real-time frame)")
            .arg(int(stats.passProgress * 100.0))
            .arg(stats.lastFrameMs, 0, 'f', 1)
            .arg(stats.totalMs / 1000.0, 0, 'f', 2);
    // A pass split into bands of rows (ReferenceSettings::frameBudgetMs): how far the next one is.
    const QString pass = stats.passProgress > 0.0
                             ? QObject::tr(" (next pass %1 %)").arg(int(stats.passProgress * 100.0))
                             : QString();
    return QObject::tr("Reference  %1 / %2 spp%3   %4 ms/frame   %5 s   RMS %6 (%7 % luminance)")
        .arg(stats.samplesPerPixel)
        .arg(settings.maxSamplesPerPixel)
        .arg(stats.converged ? QObject::tr(" (done)") : pass)
        .arg(stats.lastFrameMs, 0, 'f', 1)
        .arg(stats.totalMs / 1000.0, 0, 'f', 2)
        .arg(stats.rmsDifference, 0, 'g', 3)
        .arg(stats.rmsRelativeDifference * 100.0, 0, 'f', 2);
}

HeatScaleBar::HeatScaleBar(QWidget* parent) : QWidget(parent)
{
    setAttribute(Qt::WA_TransparentForMouseEvents);
    setToolTip(tr("Real-time minus reference, relative luminance: red = real-time brighter, blue = darker"));
}

void HeatScaleBar::setRange(float range)
{
    m_range = range;
    update();
}

QStringList HeatScaleBar::tickLabels() const
{
    const double pct = double(m_range) * 100.0;
    return {QStringLiteral("-%1 %").arg(pct, 0, 'g', 3), QStringLiteral("-%1 %").arg(pct / 2.0, 0, 'g', 3),
            QStringLiteral("0"), QStringLiteral("+%1 %").arg(pct / 2.0, 0, 'g', 3),
            QStringLiteral("+%1 %").arg(pct, 0, 'g', 3)};
}

QSize HeatScaleBar::sizeHint() const
{
    return {280, kBarHeight + fontMetrics().height() * 2 + 10};
}

void HeatScaleBar::paintEvent(QPaintEvent*)
{
    QPainter p(this);
    p.fillRect(rect(), QColor(0, 0, 0, 170));
    const QFontMetrics fm = fontMetrics();
    const QRect bar(kMargin, 4 + fm.height(), width() - 2 * kMargin, kBarHeight);
    QLinearGradient g(bar.topLeft(), bar.topRight());
    for (int i = 0; i <= kGradientStops; ++i) {
        const float t = float(i) / float(kGradientStops);
        const glm::vec3 c = differenceHeatColour(2.0f * t - 1.0f);
        g.setColorAt(t, QColor::fromRgbF(c.r, c.g, c.b));
    }
    p.fillRect(bar, g);
    p.setPen(Qt::white);
    p.drawText(QRect(kMargin, 2, width() - 2 * kMargin, fm.height()), Qt::AlignLeft,
               tr("real-time vs reference (luminance)"));
    const QStringList ticks = tickLabels();
    for (int i = 0; i < ticks.size(); ++i) {
        const int x = bar.left() + bar.width() * i / (int(ticks.size()) - 1);
        p.drawLine(x, bar.bottom(), x, bar.bottom() + 3);
        const int w = fm.horizontalAdvance(ticks[i]);
        const int left = std::clamp(x - w / 2, 0, width() - w);
        p.drawText(left, bar.bottom() + 4 + fm.ascent(), ticks[i]);
    }
}

ReferenceOverlay::ReferenceOverlay(QWidget* viewport)
    : QObject(viewport), m_viewport(viewport), m_stats(new QLabel(viewport)), m_bar(new HeatScaleBar(viewport))
{
    m_stats->setObjectName("referenceStats");
    m_stats->setAttribute(Qt::WA_TransparentForMouseEvents);
    m_stats->setStyleSheet("QLabel { color: white; background: rgba(0, 0, 0, 170); padding: 2px 6px; }");
    m_bar->setObjectName("referenceScaleBar");
    m_stats->hide();
    m_bar->hide();
}

void ReferenceOverlay::sync(bool active, const ReferenceStats& stats, const ReferenceSettings& settings)
{
    m_stats->setVisible(active);
    const bool difference = active && settings.view == ReferenceView::Difference;
    m_bar->setVisible(difference);
    if (!active)
        return;
    m_stats->setText(referenceStatsText(stats, settings));
    m_stats->adjustSize();
    int bottom = m_viewport->height() - kMargin;
    m_stats->move(kMargin, bottom - m_stats->height());
    bottom -= m_stats->height() + 4;
    if (difference) {
        m_bar->setRange(settings.differenceRange);
        m_bar->resize(m_bar->sizeHint());
        m_bar->move(kMargin, bottom - m_bar->height());
    }
}

} // namespace lookbench::editor
