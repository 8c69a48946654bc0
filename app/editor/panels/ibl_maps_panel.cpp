// brdf_lut.h brings in libepoxy, which must precede the Qt OpenGL headers of the viewport.
#include "ibl/brdf_lut.h"

#include "editor/panels/ibl_maps_panel.h"

#include "editor/viewport/viewport_widget.h"
#include "editor/widgets/color_button.h"
#include "editor/widgets/float_control.h"

#include <QComboBox>
#include <QEvent>
#include <QFormLayout>
#include <QLabel>
#include <QMouseEvent>
#include <QVBoxLayout>

#include <cmath>

namespace lookbench::editor {
namespace {
constexpr int kPreviewWidth = 256; // lat-long previews are 256 x 128
enum Kind { kEnvironment = -1, kIrradiance = -2, kLut = -3 }; // >= 0: prefilter mip
} // namespace

IblMapsPanel::IblMapsPanel(ViewportWidget* viewport, QWidget* parent)
    : QWidget(parent), m_viewport(viewport), m_map(new QComboBox(this)), m_exposure(new FloatControl(-10, 10, 1, this)),
      m_picture(new QLabel(this)), m_readout(new QLabel(this))
{
    auto* layout = new QVBoxLayout(this);
    auto* form = new QFormLayout;
    form->addRow(tr("Map"), m_map);
    form->addRow(tr("View exposure (EV)"), m_exposure);
    layout->addLayout(form);
    m_picture->setMinimumSize(kPreviewWidth, kPreviewWidth / 2);
    m_picture->setAlignment(Qt::AlignCenter);
    m_picture->setMouseTracking(true);
    m_picture->installEventFilter(this);
    layout->addWidget(m_picture);
    m_readout->setTextInteractionFlags(Qt::TextSelectableByMouse);
    layout->addWidget(m_readout);
    layout->addStretch(1);
    connect(m_map, &QComboBox::activated, this, [this] { showSelected(); });
    connect(m_exposure, &FloatControl::valueEdited, this, [this] { redraw(); });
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

void IblMapsPanel::showSelected()
{
    const int kind = m_map->currentData().toInt();
    if (kind == kLut) {
        int size = 0;
        const std::vector<float>& table = BrdfLut::table(&size);
        m_image = HdrImage{};
        m_image.width = m_image.height = size;
        m_image.pixels.resize(size_t(size) * size_t(size));
        // GPU rows run roughness 0 -> 1 upwards; shown like the files: the top row is the roughest.
        for (int y = 0; y < size; ++y)
            for (int x = 0; x < size; ++x) {
                const size_t src = (size_t(size - 1 - y) * size_t(size) + size_t(x)) * 2;
                m_image.at(x, y) = glm::vec3(table[src], table[src + 1], 0.0f);
            }
    } else if (kind == kEnvironment) {
        m_image = m_viewport->iblMapImage(IblMap::Environment, 0, kPreviewWidth);
    } else if (kind == kIrradiance) {
        m_image = m_viewport->iblMapImage(IblMap::Irradiance, 0, kPreviewWidth);
    } else {
        m_image = m_viewport->iblMapImage(IblMap::Prefiltered, kind, kPreviewWidth);
    }
    redraw();
}

void IblMapsPanel::redraw()
{
    if (m_image.width <= 0) {
        m_picture->setText(tr("No environment baked yet"));
        return;
    }
    const float scale = std::exp2(float(m_exposure->value()));
    QImage image(m_image.width, m_image.height, QImage::Format_RGB32);
    for (int y = 0; y < m_image.height; ++y)
        for (int x = 0; x < m_image.width; ++x) {
            const glm::vec3 v = m_image.at(x, y) * scale;
            image.setPixel(x, y, qRgb(int(srgbEncode(v.r) * 255.0f + 0.5f), int(srgbEncode(v.g) * 255.0f + 0.5f),
                                      int(srgbEncode(v.b) * 255.0f + 0.5f)));
        }
    m_picture->setPixmap(QPixmap::fromImage(image.scaled(kPreviewWidth, kPreviewWidth * m_image.height / m_image.width)));
}

QString IblMapsPanel::valueText(int x, int y) const
{
    if (x < 0 || y < 0 || x >= m_image.width || y >= m_image.height)
        return {};
    const glm::vec3 v = m_image.at(x, y);
    return QStringLiteral("(%1, %2): %3 %4 %5").arg(x).arg(y).arg(double(v.r), 0, 'f', 4).arg(double(v.g), 0, 'f', 4)
        .arg(double(v.b), 0, 'f', 4);
}

QString IblMapsPanel::readout() const
{
    return m_readout->text();
}

bool IblMapsPanel::eventFilter(QObject* watched, QEvent* event)
{
    if (watched == m_picture && event->type() == QEvent::MouseMove && m_image.width > 0) {
        const QPixmap pixmap = m_picture->pixmap();
        const QPointF p = static_cast<QMouseEvent*>(event)->position();
        // The pixmap is centred in the label: map the cursor into image texels.
        const QPointF origin((m_picture->width() - pixmap.width()) / 2.0, (m_picture->height() - pixmap.height()) / 2.0);
        const int x = int(std::floor((p.x() - origin.x()) * m_image.width / std::max(pixmap.width(), 1)));
        const int y = int(std::floor((p.y() - origin.y()) * m_image.height / std::max(pixmap.height(), 1)));
        m_readout->setText(valueText(x, y));
    }
    return QWidget::eventFilter(watched, event);
}

} // namespace lookbench::editor
