#include "editor/widgets/hdr_image_view.h"

#include "editor/widgets/color_button.h"

#include <QMouseEvent>
#include <QPainter>

#include <algorithm>
#include <cmath>

namespace lookbench::editor {

HdrImageView::HdrImageView(QWidget* parent) : QWidget(parent)
{
    setMouseTracking(true);
    setMinimumSize(128, 64);
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
}

void HdrImageView::setImage(HdrImage image)
{
    m_image = std::move(image);
    encode();
}

void HdrImageView::setExposure(double ev)
{
    if (ev == m_exposure)
        return;
    m_exposure = ev;
    encode();
}

void HdrImageView::encode()
{
    if (m_image.width <= 0 || m_image.height <= 0) {
        m_shown = {};
        update();
        return;
    }
    const float scale = std::exp2(float(m_exposure));
    m_shown = QImage(m_image.width, m_image.height, QImage::Format_RGB32);
    const auto code = [](float v) { return int(srgbEncode(v) * 255.0f + 0.5f); };
    for (int y = 0; y < m_image.height; ++y) {
        auto* row = reinterpret_cast<QRgb*>(m_shown.scanLine(y));
        for (int x = 0; x < m_image.width; ++x) {
            const glm::vec3 v = m_image.at(x, y) * scale;
            row[x] = qRgb(code(v.r), code(v.g), code(v.b));
        }
    }
    update();
}

QRect HdrImageView::imageRect() const
{
    if (m_shown.isNull())
        return {};
    const QSize fitted = m_shown.size().scaled(size(), Qt::KeepAspectRatio);
    return QRect(QPoint((width() - fitted.width()) / 2, (height() - fitted.height()) / 2), fitted);
}

QPoint HdrImageView::texelAt(QPointF p) const
{
    const QRect r = imageRect();
    if (r.isEmpty() || !QRectF(r).contains(p))
        return {-1, -1};
    const int x = int(std::floor((p.x() - r.x()) * m_image.width / r.width()));
    const int y = int(std::floor((p.y() - r.y()) * m_image.height / r.height()));
    return {std::clamp(x, 0, m_image.width - 1), std::clamp(y, 0, m_image.height - 1)};
}

QString HdrImageView::valueText(int x, int y) const
{
    if (x < 0 || y < 0 || x >= m_image.width || y >= m_image.height)
        return {};
    const glm::vec3 v = m_image.at(x, y);
    return QStringLiteral("(%1, %2): %3 %4 %5").arg(x).arg(y).arg(double(v.r), 0, 'f', 4).arg(double(v.g), 0, 'f', 4)
        .arg(double(v.b), 0, 'f', 4);
}

void HdrImageView::paintEvent(QPaintEvent*)
{
    QPainter painter(this);
    if (m_shown.isNull()) {
        painter.drawText(rect(), Qt::AlignCenter, tr("No environment baked yet"));
        return;
    }
    painter.drawImage(imageRect(), m_shown); // nearest: each texel a block, as the readout counts them
}

void HdrImageView::mouseMoveEvent(QMouseEvent* event)
{
    const QPoint t = texelAt(event->position());
    emit hovered(valueText(t.x(), t.y()));
    QWidget::mouseMoveEvent(event);
}

void HdrImageView::leaveEvent(QEvent* event)
{
    emit hovered({});
    QWidget::leaveEvent(event);
}

} // namespace lookbench::editor
