#pragma once
// A swatch button for a linear RGB colour: the dialog works in display (sRGB-encoded) values as
// artists expect, the value it hands out is scene-linear.

#include <glm/glm.hpp>

#include <QPushButton>

namespace lookbench::editor {

class ColorButton : public QPushButton {
    Q_OBJECT
public:
    explicit ColorButton(QWidget* parent = nullptr);
    void setLinearColor(const glm::vec3& linear);
    glm::vec3 linearColor() const { return m_color; }
    // What clicking and choosing does; also callable directly (tests, numeric entry).
    void chooseColor(const glm::vec3& linear);

signals:
    void colorEdited(const glm::vec3& linear);

private:
    void refreshSwatch();
    glm::vec3 m_color{1.0f};
};

float srgbEncode(float linear);
float srgbDecode(float encoded);

} // namespace lookbench::editor
