#pragma once
// A labelled slider with a spin box for one float. Emits valueEdited only for user input (never for
// setValue), and editFinished when a drag or a typed edit ends, so the document can close one undo step.

#include <QWidget>

class QSlider;
class QDoubleSpinBox;

namespace lookbench::editor {

class FloatControl : public QWidget {
    Q_OBJECT
public:
    FloatControl(double minimum, double maximum, int decimals, QWidget* parent = nullptr);
    void setValue(double value);
    double value() const;
    QDoubleSpinBox* spinBox() const { return m_spin; }
    QSlider* slider() const { return m_slider; }

signals:
    void valueEdited(double value);
    void editFinished();

private:
    int toSlider(double v) const;
    QSlider* m_slider;
    QDoubleSpinBox* m_spin;
    double m_min, m_max;
    bool m_updating = false;
};

} // namespace lookbench::editor
