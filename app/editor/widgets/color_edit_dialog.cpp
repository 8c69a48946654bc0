#include "editor/widgets/color_edit_dialog.h"

#include "editor/widgets/color_button.h"

#include <QColorDialog>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLineEdit>
#include <QRegularExpressionValidator>
#include <QVBoxLayout>

namespace lookbench::editor {

ColorEditDialog::ColorEditDialog(const glm::vec3& initialLinear, QWidget* parent)
    : QDialog(parent), m_picker(new QColorDialog(this)), m_hex(new QLineEdit(this)), m_initial(initialLinear),
      m_linear(initialLinear)
{
    setWindowTitle(tr("Colour"));
    setSizeGripEnabled(true);
    // Qt's picker as a child widget: its wheel, HSV and RGB fields, without its own buttons.
    m_picker->setWindowFlags(Qt::Widget);
    m_picker->setOptions(QColorDialog::DontUseNativeDialog | QColorDialog::NoButtons);
    m_picker->setCurrentColor(srgbColorOf(initialLinear));

    auto* values = new QGroupBox(tr("Values"), this);
    auto* form = new QFormLayout(values);
    m_hex->setObjectName("hex");
    m_hex->setValidator(new QRegularExpressionValidator(QRegularExpression("#?[0-9A-Fa-f]{6}"), m_hex));
    m_hex->setToolTip(tr("Display-encoded sRGB, as paint programs and the web write colours"));
    form->addRow(tr("Hex (sRGB)"), m_hex);
    auto* linearRow = new QHBoxLayout;
    const char* names[] = {"linearR", "linearG", "linearB"};
    for (int c = 0; c < 3; ++c) {
        auto* field = new QDoubleSpinBox(values);
        field->setObjectName(names[c]);
        field->setRange(0.0, 1.0);
        field->setDecimals(4);
        field->setSingleStep(0.01);
        field->setKeyboardTracking(false);
        m_linearFields[size_t(c)] = field;
        linearRow->addWidget(field);
        connect(field, &QDoubleSpinBox::valueChanged, this, [this, c](double v) {
            if (m_updating)
                return;
            glm::vec3 next = m_linear;
            next[c] = float(v);
            change(next);
        });
    }
    form->addRow(tr("Linear RGB"), linearRow);
    values->setToolTip(tr("The material stores scene-linear values; the swatch and the hex field show their sRGB encoding"));

    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(m_picker);
    layout->addWidget(values);
    layout->addWidget(buttons);

    connect(m_picker, &QColorDialog::currentColorChanged, this, [this](const QColor& c) {
        if (!m_updating && c.isValid())
            change(linearOf(c));
    });
    // Escape or Return inside the embedded picker close the picker widget itself (it is a QDialog):
    // they mean this dialog.
    connect(m_picker, &QDialog::rejected, this, &ColorEditDialog::reject);
    connect(m_picker, &QDialog::accepted, this, &QDialog::accept);
    connect(m_hex, &QLineEdit::editingFinished, this, [this] { setHex(m_hex->text()); });
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    showColor();
}

void ColorEditDialog::reject()
{
    change(m_initial); // before finished(), so the revert closes the same undo step
    QDialog::reject();
}

void ColorEditDialog::setLinearColor(const glm::vec3& linear)
{
    change(glm::clamp(linear, glm::vec3(0.0f), glm::vec3(1.0f)));
}

void ColorEditDialog::setHex(const QString& srgbHex)
{
    QString text = srgbHex.trimmed();
    if (!text.startsWith('#'))
        text.prepend('#');
    const QColor c = QColor::fromString(text);
    if (c.isValid())
        change(linearOf(c));
    else
        showColor();
}

void ColorEditDialog::change(const glm::vec3& linear)
{
    // The linear value is kept as given; the 8-bit fields show its encoding, rounded.
    const bool differs = linear != m_linear;
    m_linear = linear;
    showColor();
    if (differs)
        emit colorChanged(m_linear);
}

void ColorEditDialog::showColor()
{
    m_updating = true;
    const QColor srgb = srgbColorOf(m_linear);
    if (m_picker->currentColor() != srgb)
        m_picker->setCurrentColor(srgb);
    m_hex->setText(srgb.name().toUpper());
    for (int c = 0; c < 3; ++c)
        m_linearFields[size_t(c)]->setValue(double(m_linear[c]));
    m_updating = false;
}

} // namespace lookbench::editor
