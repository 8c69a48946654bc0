#pragma once
// The colour editor behind a swatch: Qt's colour picker (hue/saturation/value, RGB and the hex
// "HTML" field, all in display sRGB as artists read colours) beside the scene-linear RGB floats the
// material stores. Every change is emitted at once for a live preview; Cancel restores the colour
// the dialog opened on.

#include <glm/glm.hpp>

#include <QDialog>

#include <array>

class QColorDialog;
class QDoubleSpinBox;
class QLineEdit;

namespace lookbench::editor {

class ColorEditDialog : public QDialog {
    Q_OBJECT
public:
    ColorEditDialog(const glm::vec3& initialLinear, QWidget* parent = nullptr);

    glm::vec3 linearColor() const { return m_linear; }
    glm::vec3 initialColor() const { return m_initial; }
    // As typing into the fields does.
    void setLinearColor(const glm::vec3& linear);
    void setHex(const QString& srgbHex); // "#RRGGBB"
    QColorDialog* picker() const { return m_picker; }
    QDoubleSpinBox* linearField(int channel) const { return m_linearFields[size_t(channel)]; }
    QLineEdit* hexField() const { return m_hex; }

    void reject() override; // Cancel, Escape, the close button: back to the initial colour

signals:
    void colorChanged(const glm::vec3& linear);

private:
    void showColor(); // puts m_linear into every field without feeding back
    void change(const glm::vec3& linear);

    QColorDialog* m_picker;
    std::array<QDoubleSpinBox*, 3> m_linearFields{};
    QLineEdit* m_hex;
    glm::vec3 m_initial;
    glm::vec3 m_linear;
    bool m_updating = false;
};

} // namespace lookbench::editor
