#include "editor/widgets/color_button.h"

#include "editor/widgets/color_edit_dialog.h"

#include <QPainter>
#include <QStyleOptionButton>
#include <QStylePainter>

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

QColor srgbColorOf(const glm::vec3& linear)
{
    const auto code = [](float v) { return int(std::lround(srgbEncode(v) * 255.0f)); };
    return QColor(code(linear.r), code(linear.g), code(linear.b));
}

glm::vec3 linearOf(const QColor& srgb)
{
    return {srgbDecode(float(srgb.red()) / 255.0f), srgbDecode(float(srgb.green()) / 255.0f),
            srgbDecode(float(srgb.blue()) / 255.0f)};
}

ColorButton::ColorButton(QWidget* parent) : QPushButton(parent)
{
    setMinimumWidth(60);
    setMinimumHeight(22);
    refreshSwatch();
    connect(this, &QPushButton::clicked, this, [this] { openDialog(); });
}

ColorEditDialog* ColorButton::openDialog()
{
    if (m_dialog) { // one editor per swatch: a second click brings it forward
        m_dialog->raise();
        m_dialog->activateWindow();
        return nullptr;
    }
    // Parented to the window, not to the swatch: it takes the application's style and palette.
    m_dialog = new ColorEditDialog(m_color, window());
    m_dialog->setAttribute(Qt::WA_DeleteOnClose);
    connect(m_dialog, &ColorEditDialog::colorChanged, this, [this](const glm::vec3& c) { chooseColor(c); });
    connect(m_dialog, &QDialog::finished, this, [this] { emit editFinished(); });
    // A non-modal tool window (issue 19): the viewport keeps orbiting while the colour is picked, and
    // the window stays above the editor without a taskbar entry of its own.
    m_dialog->setWindowFlag(Qt::Tool);
    m_dialog->setModal(false);
    m_dialog->show();
    return m_dialog;
}

ColorEditDialog* ColorButton::dialog() const
{
    return m_dialog.data();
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

QColor ColorButton::swatchColor() const
{
    return srgbColorOf(m_color);
}

void ColorButton::refreshSwatch()
{
    const QColor c = swatchColor();
    setToolTip(QStringLiteral("%1  (linear %2, %3, %4)")
                   .arg(c.name().toUpper())
                   .arg(double(m_color.r), 0, 'f', 4)
                   .arg(double(m_color.g), 0, 'f', 4)
                   .arg(double(m_color.b), 0, 'f', 4));
    update();
}

void ColorButton::paintEvent(QPaintEvent*)
{
    QStylePainter painter(this);
    QStyleOptionButton option;
    initStyleOption(&option);
    option.text.clear();
    painter.drawControl(QStyle::CE_PushButtonBevel, option);
    // The swatch itself: one flat fill of the exact colour inside the button's frame.
    const QRect swatch = style()->subElementRect(QStyle::SE_PushButtonContents, &option, this).adjusted(1, 1, -1, -1);
    painter.fillRect(swatch, swatchColor());
    painter.setPen(palette().color(QPalette::Shadow));
    painter.drawRect(swatch.adjusted(0, 0, -1, -1));
}

} // namespace lookbench::editor
