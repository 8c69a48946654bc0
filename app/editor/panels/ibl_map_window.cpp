#include "editor/panels/ibl_map_window.h"

#include "editor/widgets/hdr_image_view.h"

#include <QLabel>
#include <QVBoxLayout>

namespace lookbench::editor {

IblMapWindow::IblMapWindow(QWidget* parent) : QWidget(parent, Qt::Window), m_view(new HdrImageView(this)),
                                              m_readout(new QLabel(this))
{
    setObjectName("iblMapWindow");
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(m_view, 1);
    m_readout->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_readout->setMinimumHeight(m_readout->fontMetrics().height() + 4);
    layout->addWidget(m_readout);
    connect(m_view, &HdrImageView::hovered, m_readout, &QLabel::setText);
    resize(1024, 560);
}

void IblMapWindow::showMap(HdrImage image, const QString& title, double exposureEV)
{
    setWindowTitle(tr("IBL map: %1").arg(title));
    m_view->setExposure(exposureEV);
    m_view->setImage(std::move(image));
    m_readout->clear();
}

void IblMapWindow::setExposure(double ev)
{
    m_view->setExposure(ev);
}

QString IblMapWindow::readout() const
{
    return m_readout->text();
}

} // namespace lookbench::editor
