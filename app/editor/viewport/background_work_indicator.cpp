#include "editor/viewport/background_work_indicator.h"

#include "editor/viewport/viewport_widget.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>

namespace lookbench::editor {

BackgroundWorkIndicator::BackgroundWorkIndicator(ViewportWidget* viewport, QWidget* parent)
    : QWidget(parent), m_label(new QLabel(this)), m_progress(new QProgressBar(this))
{
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(m_label);
    layout->addWidget(m_progress);
    m_progress->setRange(0, 100);
    m_progress->setMaximumWidth(120);
    m_progress->setTextVisible(false);
    QSizePolicy keepPlace = m_progress->sizePolicy(); // the bar going does not relayout the status bar
    keepPlace.setRetainSizeWhenHidden(true);
    m_progress->setSizePolicy(keepPlace);
    setVisible(false);
    connect(viewport, &ViewportWidget::backgroundProgress, this, &BackgroundWorkIndicator::show);
}

void BackgroundWorkIndicator::show(const QString& text, int percent)
{
    m_label->setText(text);
    setToolTip(text);
    // A bake's end stays on the label (without the bar) until the next bake starts.
    if (percent >= 0)
        m_progress->setValue(percent);
    m_progress->setVisible(percent >= 0);
    setVisible(!text.isEmpty());
}

QString BackgroundWorkIndicator::text() const
{
    return m_label->text();
}

int BackgroundWorkIndicator::percent() const
{
    return isHidden() || m_progress->isHidden() ? -1 : m_progress->value();
}

} // namespace lookbench::editor
