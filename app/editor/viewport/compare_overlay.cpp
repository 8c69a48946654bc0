#include "editor/viewport/compare_overlay.h"

#include "editor/widgets/display_names.h"

#include <QImage>
#include <QLabel>
#include <QPainter>
#include <QStringList>

#include <algorithm>
#include <cmath>

namespace lookbench::editor {
namespace {
// The display pass's rounding of a pane edge (DisplayPass::drawPanes), so a label box and a pane
// rectangle agree with the pixels to the last column.
int paneEdge(float fraction, int size)
{
    if (!(fraction > 0.0f))
        return 0;
    return std::clamp(int(std::ceil(double(fraction) * size - 0.5)), 0, size);
}

QString viewSuffix(DisplayView view)
{
    switch (view) {
    case DisplayView::FalseColour: return QStringLiteral("  false colour");
    case DisplayView::Clipping: return QStringLiteral("  clipping");
    case DisplayView::Image: break;
    }
    return {};
}

constexpr char kLabelStyle[] = "QLabel { color: white; background: rgba(0, 0, 0, 160); padding: 2px 5px; }";
} // namespace

QString comparePaneLabel(const DisplaySettings& s, int paneIndex)
{
    const QString name = s.encoding == DisplayEncoding::Ocio
                             ? QString::fromStdString(s.ocioView.empty() ? std::string("OCIO") : s.ocioView)
                             : tonemapperLabel(s.tonemapper);
    const QString ev = QString::asprintf("%+.1f EV", double(s.exposureEV));
    return QStringLiteral("%1  %2  %3%4").arg(QChar('A' + std::clamp(paneIndex, 0, 3)), name, ev, viewSuffix(s.view));
}

std::vector<QRect> comparePaneRects(const SceneDescription& scene, int width, int height)
{
    std::vector<QRect> rects;
    if (scene.compare.mode == CompareView::Mode::Off)
        return rects;
    for (const DisplayPane& p : comparePanes(scene)) {
        const int x0 = paneEdge(p.x0, width), x1 = paneEdge(p.x1, width);
        // Panes count y from the bottom (GL); Qt's rows count from the top.
        const int top = height - paneEdge(p.y1, height), bottom = height - paneEdge(p.y0, height);
        rects.emplace_back(QPoint(x0, top), QSize(x1 - x0, bottom - top));
    }
    return rects;
}

namespace {
// Each pane's label (white text on a dark box at its top-left corner); the boxes, in pane order.
std::vector<QRect> paintPaneLabels(QImage& image, const std::vector<QRect>& panes, const QStringList& texts)
{
    std::vector<QRect> boxes;
    if (panes.empty())
        return boxes;
    QPainter painter(&image);
    QFont font = painter.font();
    // Readable at any export size: about 1/40 of the image height, never below 9 px.
    font.setPixelSize(std::max(9, image.height() / 40));
    painter.setFont(font);
    const QFontMetrics metrics(font);
    const int margin = std::max(2, font.pixelSize() / 2);
    for (size_t i = 0; i < panes.size(); ++i) {
        const QRect& pane = panes[i];
        if (pane.isEmpty()) {
            boxes.emplace_back();
            continue;
        }
        const QString& text = texts[qsizetype(i)];
        QRect box(pane.topLeft() + QPoint(margin, margin),
                  QSize(metrics.horizontalAdvance(text) + 2 * margin, metrics.height() + margin));
        box = box.intersected(pane);
        painter.fillRect(box, QColor(0, 0, 0, 170));
        painter.setPen(Qt::white);
        painter.setClipRect(box);
        painter.drawText(box, Qt::AlignCenter, text);
        painter.setClipping(false);
        boxes.push_back(box);
    }
    return boxes;
}
} // namespace

std::vector<QRect> paintCompareLabels(QImage& image, const SceneDescription& scene)
{
    const std::vector<QRect> panes = comparePaneRects(scene, image.width(), image.height());
    QStringList texts;
    for (size_t i = 0; i < panes.size(); ++i)
        texts << comparePaneLabel(comparePaneSettings(scene, int(i)), int(i));
    return paintPaneLabels(image, panes, texts);
}

std::vector<QRect> paintAbLabels(QImage& image, const SceneDescription& scene, const QString& a, const QString& b)
{
    SceneDescription wipe = scene;
    wipe.compare.mode = CompareView::Mode::Wipe; // the A/B sides lie as a wipe's panes
    return paintPaneLabels(image, comparePaneRects(wipe, image.width(), image.height()), {a, b});
}

CompareOverlay::CompareOverlay(QWidget* viewport)
    : QObject(viewport), m_viewport(viewport), m_divider(new QWidget(viewport))
{
    for (QLabel*& label : m_labels) {
        label = new QLabel(viewport);
        label->setStyleSheet(kLabelStyle);
        label->setAttribute(Qt::WA_TransparentForMouseEvents);
        label->hide();
    }
    m_divider->setAttribute(Qt::WA_TransparentForMouseEvents);
    m_divider->setStyleSheet("background: rgba(255, 255, 255, 200);");
    m_divider->setAttribute(Qt::WA_StyledBackground);
    m_divider->hide();
}

void CompareOverlay::setAb(bool on, const QString& a, const QString& b)
{
    m_ab = on;
    m_abText = {a, b};
}

void CompareOverlay::sync(const SceneDescription& shown)
{
    // A/B: the two sides of the divider, as a wipe's panes lie.
    SceneDescription scene = shown;
    if (m_ab)
        scene.compare.mode = CompareView::Mode::Wipe;
    const std::vector<QRect> panes = comparePaneRects(scene, m_viewport->width(), m_viewport->height());
    for (size_t i = 0; i < m_labels.size(); ++i) {
        QLabel* label = m_labels[i];
        if (i >= panes.size() || panes[i].isEmpty()) {
            label->hide();
            continue;
        }
        // A narrow pane gets an elided label rather than one that runs into its neighbour.
        const QString text = m_ab ? m_abText[std::min<size_t>(i, 1)] : comparePaneLabel(comparePaneSettings(scene, int(i)), int(i));
        label->setText(label->fontMetrics().elidedText(text, Qt::ElideRight, std::max(panes[i].width() - 24, 20)));
        label->setToolTip(text);
        label->adjustSize();
        label->move(panes[i].topLeft() + QPoint(6, 6));
        label->show();
        label->raise();
    }
    if (scene.compare.mode == CompareView::Mode::Wipe && panes.size() == 2) {
        m_divider->setGeometry(panes[1].left() - 1, 0, 2, m_viewport->height());
        m_divider->show();
        m_divider->raise();
    } else {
        m_divider->hide();
    }
}

bool CompareOverlay::nearDivider(const SceneDescription& scene, QPointF pos) const
{
    if (scene.compare.mode != CompareView::Mode::Wipe && !m_ab)
        return false;
    const double x = double(std::clamp(scene.compare.divider, 0.0f, 1.0f)) * m_viewport->width();
    return std::abs(pos.x() - x) <= kDividerGrabPixels;
}

} // namespace lookbench::editor
