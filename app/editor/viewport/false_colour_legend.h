#pragma once
// The false-colour view's legend: one swatch per band, -5..+5 stops around middle grey, in the
// palette the display pass uses (math/tonemap.h falseColourPalette), painted over the viewport's
// top-right corner while the view is on (Display panel > View > False colour).

#include <QWidget>

namespace lookbench::editor {

class FalseColourLegend : public QWidget {
    Q_OBJECT
public:
    explicit FalseColourLegend(QWidget* viewport);
    // Shows the legend when `on` and keeps it in the viewport's top-right corner.
    void sync(bool on);

protected:
    void paintEvent(QPaintEvent* event) override;
};

} // namespace lookbench::editor
