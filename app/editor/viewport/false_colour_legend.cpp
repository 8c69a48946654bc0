#include "editor/viewport/false_colour_legend.h"

#include "math/tonemap.h"

#include <QPainter>

namespace lookbench::editor {
namespace {
constexpr int kSwatch = 16;
constexpr int kLabelWidth = 34;
constexpr int kBands = 2 * tonemap::kFalseColourStops + 1;
} // namespace

FalseColourLegend::FalseColourLegend(QWidget* viewport) : QWidget(viewport)
{
    setObjectName("falseColourLegend");
    setAttribute(Qt::WA_TransparentForMouseEvents);
    setFixedSize(kSwatch + kLabelWidth + 8, kBands * kSwatch + 8);
    setToolTip(tr("Stops above middle grey (0.18) after exposure"));
    hide();
}

void FalseColourLegend::sync(bool on)
{
    setVisible(on);
    if (on) {
        move(parentWidget()->width() - width() - 4, 4);
        raise();
    }
}

void FalseColourLegend::paintEvent(QPaintEvent*)
{
    QPainter p(this);
    p.fillRect(rect(), QColor(0, 0, 0, 160));
    p.setPen(Qt::white);
    // Brightest at the top, as a light meter reads.
    for (int i = 0; i < kBands; ++i) {
        const int stop = tonemap::kFalseColourStops - i;
        const glm::vec3 c = glm::clamp(tonemap::falseColourPalette(stop), 0.0f, 1.0f);
        const QRect swatch(4, 4 + i * kSwatch, kSwatch, kSwatch);
        p.fillRect(swatch, QColor::fromRgbF(c.r, c.g, c.b));
        p.drawText(QRect(swatch.right() + 4, swatch.top(), kLabelWidth, kSwatch), Qt::AlignVCenter | Qt::AlignLeft,
                   stop == 0 ? QStringLiteral("0") : QString::asprintf("%+d", stop));
    }
}

} // namespace lookbench::editor
