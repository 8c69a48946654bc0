#pragma once
// One IBL map shown large (IBL maps dock > Show large): a resizable window of its own, the map
// scaled to fill it and its scene-linear value under the cursor in a line below.

#include "image/hdr_image.h"

#include <QWidget>

class QLabel;

namespace lookbench::editor {

class HdrImageView;

class IblMapWindow : public QWidget {
    Q_OBJECT
public:
    explicit IblMapWindow(QWidget* parent = nullptr);
    void showMap(HdrImage image, const QString& title, double exposureEV);
    void setExposure(double ev);
    HdrImageView* view() const { return m_view; }
    QString readout() const;

private:
    HdrImageView* m_view;
    QLabel* m_readout;
};

} // namespace lookbench::editor
