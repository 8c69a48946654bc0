#include "editor/widgets/float_control.h"

#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QSignalBlocker>
#include <QSlider>

#include <algorithm>
#include <cmath>

namespace lookbench::editor {

namespace {
constexpr int kSliderSteps = 1000;
}

FloatControl::FloatControl(double minimum, double maximum, int decimals, QWidget* parent)
    : QWidget(parent), m_slider(new QSlider(Qt::Horizontal, this)), m_spin(new QDoubleSpinBox(this)),
      m_min(minimum), m_max(maximum)
{
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(m_slider, 1);
    layout->addWidget(m_spin);
    m_slider->setRange(0, kSliderSteps);
    m_spin->setRange(minimum, maximum);
    m_spin->setDecimals(decimals);
    m_spin->setSingleStep(std::pow(10.0, -std::min(decimals, 2)));
    m_spin->setKeyboardTracking(false);

    connect(m_slider, &QSlider::valueChanged, this, [this](int position) {
        if (m_updating)
            return;
        const double v = m_min + (m_max - m_min) * double(position) / kSliderSteps;
        m_updating = true;
        m_spin->setValue(v);
        m_updating = false;
        emit valueEdited(m_spin->value());
    });
    connect(m_spin, &QDoubleSpinBox::valueChanged, this, [this](double v) {
        if (m_updating)
            return;
        m_updating = true;
        m_slider->setValue(toSlider(v));
        m_updating = false;
        emit valueEdited(v);
    });
    connect(m_slider, &QSlider::sliderReleased, this, &FloatControl::editFinished);
    connect(m_spin, &QDoubleSpinBox::editingFinished, this, &FloatControl::editFinished);
}

void FloatControl::setValue(double value)
{
    m_updating = true;
    m_spin->setValue(value);
    m_slider->setValue(toSlider(value));
    m_updating = false;
}

double FloatControl::value() const
{
    return m_spin->value();
}

int FloatControl::toSlider(double v) const
{
    const double t = (m_max > m_min) ? (v - m_min) / (m_max - m_min) : 0.0;
    return int(std::lround(std::clamp(t, 0.0, 1.0) * kSliderSteps));
}

} // namespace lookbench::editor
