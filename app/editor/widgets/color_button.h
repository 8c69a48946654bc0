#pragma once
// A swatch button for a linear RGB colour. The swatch is painted flat in the exact sRGB encoding of
// the value (no style sheet, no gradient, so #B03020 shows as #B03020); clicking opens a
// ColorEditDialog (a non-modal tool window, live): every change previews through colorEdited, and
// editFinished marks the end of the session so the document can make it one undo step.

#include <glm/glm.hpp>

#include <QPushButton>
#include <QPointer>

namespace lookbench::editor {

class ColorEditDialog;

class ColorButton : public QPushButton {
    Q_OBJECT
public:
    explicit ColorButton(QWidget* parent = nullptr);
    void setLinearColor(const glm::vec3& linear);
    glm::vec3 linearColor() const { return m_color; }
    // What clicking and choosing does; also callable directly (tests, numeric entry).
    void chooseColor(const glm::vec3& linear);
    // What a click does: opens the dialog on the current colour (nullptr while one is open already).
    ColorEditDialog* openDialog();
    ColorEditDialog* dialog() const;
    // The 8-bit sRGB colour the swatch shows.
    QColor swatchColor() const;

signals:
    void colorEdited(const glm::vec3& linear);
    void editFinished(); // the dialog closed (accepted or cancelled)

protected:
    void paintEvent(QPaintEvent* event) override;

private:
    void refreshSwatch();
    glm::vec3 m_color{1.0f};
    QPointer<ColorEditDialog> m_dialog;
};

float srgbEncode(float linear);
float srgbDecode(float encoded);
// The 8-bit sRGB colour of a linear value, and back (exact round trip for 8-bit colours).
QColor srgbColorOf(const glm::vec3& linear);
glm::vec3 linearOf(const QColor& srgb);

} // namespace lookbench::editor
