// brdf_lut.h brings in libepoxy, which must precede the Qt OpenGL headers of the viewport.
#include "ibl/brdf_lut.h"

#include "editor/panels/ibl_maps_panel.h"

#include "editor/panels/ibl_map_window.h"
#include "editor/viewport/viewport_widget.h"
#include "editor/widgets/float_control.h"
#include "editor/widgets/hdr_image_view.h"

#include <QComboBox>
#include <QFormLayout>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

namespace lookbench::editor {
namespace {
constexpr int kPreviewWidth = 256; // lat-long previews are 256 x 128
constexpr int kLargeWidth = 1024;  // the large window's, 1024 x 512
enum Kind { kEnvironment = -1, kIrradiance = -2, kLut = -3 }; // >= 0: prefilter mip
} // namespace

IblMapsPanel::IblMapsPanel(ViewportWidget* viewport, QWidget* parent)
    : QWidget(parent), m_viewport(viewport), m_map(new QComboBox(this)), m_exposure(new FloatControl(-10, 10, 1, this)),
      m_picture(new HdrImageView(this)), m_readout(new QLabel(this)), m_showLarge(new QPushButton(tr("Show large..."), this))
{
    auto* layout = new QVBoxLayout(this);
    auto* form = new QFormLayout;
    form->addRow(tr("Map"), m_map);
    form->addRow(tr("View exposure (EV)"), m_exposure);
    m_exposure->setValue(0.0);
    m_exposure->setDefaultValue(0.0);
    layout->addLayout(form);
    m_picture->setMinimumSize(kPreviewWidth, kPreviewWidth / 2);
    m_picture->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
    layout->addWidget(m_picture);
    m_readout->setTextInteractionFlags(Qt::TextSelectableByMouse);
    layout->addWidget(m_readout);
    m_showLarge->setToolTip(tr("The map in a window of its own, at %1 x %2").arg(kLargeWidth).arg(kLargeWidth / 2));
    layout->addWidget(m_showLarge);
    layout->addStretch(1);
    connect(m_map, &QComboBox::activated, this, [this] { showSelected(); });
    connect(m_exposure, &FloatControl::valueEdited, this, [this](double ev) {
        m_picture->setExposure(ev);
        if (m_large)
            m_large->setExposure(ev);
    });
    connect(m_picture, &HdrImageView::hovered, m_readout, &QLabel::setText);
    connect(m_showLarge, &QPushButton::clicked, this, [this] { showLarge(); });
    connect(m_viewport, &ViewportWidget::environmentChanged, this, &IblMapsPanel::reload);
    reload();
}

void IblMapsPanel::reload()
{
    const int previous = m_map->currentData().isValid() ? m_map->currentData().toInt() : kEnvironment;
    m_map->clear();
    m_map->addItem(tr("Environment cube"), int(kEnvironment));
    m_map->addItem(tr("Irradiance (E / pi)"), int(kIrradiance));
    const int levels = m_viewport->prefilterLevels();
    for (int m = 0; m < levels; ++m) {
        // CONVENTIONS: mip m of M holds roughness m / (M - 1).
        const double r = levels > 1 ? double(m) / double(levels - 1) : 0.0;
        m_map->addItem(tr("Prefilter mip %1 (roughness %2)").arg(m).arg(r, 0, 'f', 3), m);
    }
    m_map->addItem(tr("BRDF LUT (R = scale, G = bias)"), int(kLut));
    const int index = m_map->findData(previous);
    m_map->setCurrentIndex(index >= 0 ? index : 0);
    showSelected();
}

HdrImage IblMapsPanel::mapImage(int kind, int width) const
{
    if (kind == kLut) {
        int size = 0;
        const std::vector<float>& table = BrdfLut::table(&size);
        HdrImage image;
        image.width = image.height = size;
        image.pixels.resize(size_t(size) * size_t(size));
        // GPU rows run roughness 0 -> 1 upwards; shown like the files: the top row is the roughest.
        for (int y = 0; y < size; ++y)
            for (int x = 0; x < size; ++x) {
                const size_t src = (size_t(size - 1 - y) * size_t(size) + size_t(x)) * 2;
                image.at(x, y) = glm::vec3(table[src], table[src + 1], 0.0f);
            }
        return image;
    }
    if (kind == kEnvironment)
        return m_viewport->iblMapImage(IblMap::Environment, 0, width);
    if (kind == kIrradiance)
        return m_viewport->iblMapImage(IblMap::Irradiance, 0, width);
    return m_viewport->iblMapImage(IblMap::Prefiltered, kind, width);
}

void IblMapsPanel::showSelected()
{
    m_image = mapImage(m_map->currentData().toInt(), kPreviewWidth);
    m_picture->setExposure(m_exposure->value());
    m_picture->setImage(m_image);
    m_readout->clear();
    refreshLarge();
}

IblMapWindow* IblMapsPanel::showLarge()
{
    if (!m_large) {
        m_large = new IblMapWindow(this);
        m_large->setAttribute(Qt::WA_DeleteOnClose);
    }
    refreshLarge();
    m_large->show();
    m_large->raise();
    m_large->activateWindow();
    return m_large;
}

IblMapWindow* IblMapsPanel::largeWindow() const
{
    return m_large.data();
}

void IblMapsPanel::refreshLarge()
{
    if (m_large)
        m_large->showMap(mapImage(m_map->currentData().toInt(), kLargeWidth), m_map->currentText(), m_exposure->value());
}

QString IblMapsPanel::valueText(int x, int y) const
{
    return m_picture->valueText(x, y);
}

QString IblMapsPanel::readout() const
{
    return m_readout->text();
}

} // namespace lookbench::editor
