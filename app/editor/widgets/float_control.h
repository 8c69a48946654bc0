#pragma once
// A labelled slider with a spin box for one float. Emits valueEdited only for user input (never for
// setValue), and editFinished when a drag or a typed edit ends, so the document can close one undo step.
// The slider drags relative to where it was grabbed, at a rate of the whole range per
// max(groove width, kFullRangeDragPixels) pixels, ten times finer with Shift held (Blender's and
// Substance's modifier); a double-click resets it to its default, when it has one.

#include <QWidget>

#include <optional>

class QSlider;
class QDoubleSpinBox;

namespace lookbench::editor {

class FloatControl : public QWidget {
    Q_OBJECT
public:
    // A drag this long sweeps the whole range (a wider groove takes its own width).
    static constexpr int kFullRangeDragPixels = 400;
    static constexpr double kFineFactor = 0.1;

    FloatControl(double minimum, double maximum, int decimals, QWidget* parent = nullptr);
    void setValue(double value);
    double value() const;
    // What a double-click restores (the parameter's default); none by default.
    void setDefaultValue(double value);
    std::optional<double> defaultValue() const { return m_default; }
    // As a double-click does: the default, as a user edit (valueEdited, editFinished).
    void resetToDefault();
    // Value change per pixel of slider drag, without and with the fine modifier.
    double dragRate(bool fine) const;
    QDoubleSpinBox* spinBox() const { return m_spin; }
    QSlider* slider() const { return m_slider; }

signals:
    void valueEdited(double value);
    void editFinished();

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    int toSlider(double v) const;
    void applyUserValue(double v);
    QSlider* m_slider;
    QDoubleSpinBox* m_spin;
    double m_min, m_max;
    bool m_updating = false;
    std::optional<double> m_default;
    // The drag in progress: where it was grabbed (or the modifier last changed) and the value then.
    bool m_dragging = false;
    bool m_dragFine = false;
    double m_dragStartX = 0.0;
    double m_dragStartValue = 0.0;
};

} // namespace lookbench::editor
