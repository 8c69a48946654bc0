#include "editor/widgets/float_control.h"

#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QMouseEvent>
#include <QSignalBlocker>
#include <QSlider>
#include <QStyle>
#include <QStyleOptionSlider>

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
    m_slider->installEventFilter(this);
    m_spin->setRange(minimum, maximum);
    m_spin->setDecimals(decimals);
    m_spin->setSingleStep(std::pow(10.0, -std::min(decimals, 2)));
    m_spin->setKeyboardTracking(false);
    m_slider->setToolTip(tr("Drag to change, Shift+drag for fine control"));

    connect(m_slider, &QSlider::valueChanged, this, [this](int position) {
        if (m_updating)
            return; // keys and the wheel: mouse drags are handled in eventFilter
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
    connect(m_spin, &QDoubleSpinBox::editingFinished, this, &FloatControl::editFinished);
    // The slider must start where the spin box does (0 clamped into the range), not at its left end.
    setValue(std::clamp(0.0, std::min(minimum, maximum), std::max(minimum, maximum)));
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

void FloatControl::setDefaultValue(double value)
{
    m_default = value;
    m_slider->setToolTip(tr("Drag to change, Shift+drag for fine control, double-click to reset to %1")
                             .arg(value, 0, 'f', m_spin->decimals()));
}

void FloatControl::resetToDefault()
{
    if (!m_default)
        return;
    applyUserValue(*m_default);
    emit editFinished();
}

double FloatControl::dragRate(bool fine) const
{
    QStyleOptionSlider option;
    option.initFrom(m_slider);
    option.orientation = Qt::Horizontal;
    option.minimum = m_slider->minimum();
    option.maximum = m_slider->maximum();
    const QRect groove = m_slider->style()->subControlRect(QStyle::CC_Slider, &option, QStyle::SC_SliderGroove, m_slider);
    const double pixels = std::max(groove.width(), kFullRangeDragPixels);
    return (m_max - m_min) / pixels * (fine ? kFineFactor : 1.0);
}

void FloatControl::applyUserValue(double v)
{
    const double before = m_spin->value();
    setValue(std::clamp(v, std::min(m_min, m_max), std::max(m_min, m_max)));
    if (m_spin->value() != before)
        emit valueEdited(m_spin->value());
}

bool FloatControl::eventFilter(QObject* watched, QEvent* event)
{
    if (watched != m_slider || !m_slider->isEnabled())
        return QWidget::eventFilter(watched, event);
    switch (event->type()) {
    case QEvent::MouseButtonPress: {
        auto* mouse = static_cast<QMouseEvent*>(event);
        if (mouse->button() != Qt::LeftButton)
            break;
        m_dragging = true;
        m_dragFine = mouse->modifiers() & Qt::ShiftModifier;
        m_dragStartX = mouse->position().x();
        m_dragStartValue = value();
        m_slider->setSliderDown(true);
        return true; // no jump to the click: the drag is relative
    }
    case QEvent::MouseMove: {
        auto* mouse = static_cast<QMouseEvent*>(event);
        if (!m_dragging)
            break;
        const bool fine = mouse->modifiers() & Qt::ShiftModifier;
        if (fine != m_dragFine) { // pressing or letting go of Shift mid-drag: carry on from here
            m_dragFine = fine;
            m_dragStartX = mouse->position().x();
            m_dragStartValue = value();
        }
        applyUserValue(m_dragStartValue + (mouse->position().x() - m_dragStartX) * dragRate(fine));
        return true;
    }
    case QEvent::MouseButtonRelease: {
        if (!m_dragging || static_cast<QMouseEvent*>(event)->button() != Qt::LeftButton)
            break;
        m_dragging = false;
        m_slider->setSliderDown(false);
        emit editFinished();
        return true;
    }
    case QEvent::MouseButtonDblClick:
        if (static_cast<QMouseEvent*>(event)->button() != Qt::LeftButton)
            break;
        resetToDefault();
        return true;
    default: break;
    }
    return QWidget::eventFilter(watched, event);
}

int FloatControl::toSlider(double v) const
{
    const double t = (m_max > m_min) ? (v - m_min) / (m_max - m_min) : 0.0;
    return int(std::lround(std::clamp(t, 0.0, 1.0) * kSliderSteps));
}

} // namespace lookbench::editor
