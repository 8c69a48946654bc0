#include "editor/widgets/color_button.h"

#include <QColorDialog>

#include <algorithm>
#include <cmath>

namespace lookbench::editor {

// IEC 61966-2-1 piecewise sRGB (the renderer's twin lives in image/hdr_image.h).
float srgbEncode(float linear)
{
    const float x = std::clamp(linear, 0.0f, 1.0f);
    return x <= 0.0031308f ? 12.92f * x : 1.055f * std::pow(x, 1.0f / 2.4f) - 0.055f;
}

float srgbDecode(float encoded)
{
    const float x = std::clamp(encoded, 0.0f, 1.0f);
    return x <= 0.04045f ? x / 12.92f : std::pow((x + 0.055f) / 1.055f, 2.4f);
}

ColorButton::ColorButton(QWidget* parent) : QPushButton(parent)
{
    setMinimumWidth(60);
    refreshSwatch();
    connect(this, &QPushButton::clicked, this, [this] {
        const QColor initial = QColor::fromRgbF(srgbEncode(m_color.r), srgbEncode(m_color.g), srgbEncode(m_color.b));
        const QColor picked = QColorDialog::getColor(initial, this, tr("Colour"));
        if (picked.isValid())
            chooseColor({srgbDecode(float(picked.redF())), srgbDecode(float(picked.greenF())),
                         srgbDecode(float(picked.blueF()))});
    });
}

void ColorButton::setLinearColor(const glm::vec3& linear)
{
    m_color = linear;
    refreshSwatch();
}

void ColorButton::chooseColor(const glm::vec3& linear)
{
    if (linear == m_color)
        return;
    setLinearColor(linear);
    emit colorEdited(m_color);
}

void ColorButton::refreshSwatch()
{
    const QColor c = QColor::fromRgbF(srgbEncode(m_color.r), srgbEncode(m_color.g), srgbEncode(m_color.b));
    setStyleSheet(QStringLiteral("background-color: %1; min-height: 18px;").arg(c.name()));
    setToolTip(QStringLiteral("linear %1, %2, %3").arg(double(m_color.r), 0, 'f', 3).arg(double(m_color.g), 0, 'f', 3)
                   .arg(double(m_color.b), 0, 'f', 3));
}

} // namespace lookbench::editor
