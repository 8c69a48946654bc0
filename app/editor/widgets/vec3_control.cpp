#include "editor/widgets/vec3_control.h"

#include <QDoubleSpinBox>
#include <QHBoxLayout>

namespace lookbench::editor {

Vec3Control::Vec3Control(double minimum, double maximum, double step, QWidget* parent) : QWidget(parent)
{
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    for (auto*& spin : m_spins) {
        spin = new QDoubleSpinBox(this);
        spin->setRange(minimum, maximum);
        spin->setSingleStep(step);
        spin->setDecimals(3);
        spin->setKeyboardTracking(false);
        layout->addWidget(spin);
        connect(spin, &QDoubleSpinBox::valueChanged, this, [this] {
            if (!m_updating)
                emit valueEdited(value());
        });
        connect(spin, &QDoubleSpinBox::editingFinished, this, &Vec3Control::editFinished);
    }
}

void Vec3Control::setValue(const glm::vec3& v)
{
    m_updating = true;
    for (int i = 0; i < 3; ++i)
        m_spins[size_t(i)]->setValue(double(v[i]));
    m_updating = false;
}

glm::vec3 Vec3Control::value() const
{
    return {float(m_spins[0]->value()), float(m_spins[1]->value()), float(m_spins[2]->value())};
}

} // namespace lookbench::editor
