#pragma once
// File > Export image...: the size (up to 8192 x 8192, the viewport's by default), supersampling and
// a transparent background, then the export in tiles behind a cancellable progress dialog that keeps
// the UI responsive (one tile per event-loop turn). EXR (scene-linear) keeps the viewport's exporter:
// it is limited to the GPU's framebuffer size and has neither option.

#include <QDialog>

class QCheckBox;
class QComboBox;
class QLineEdit;
class QSpinBox;

namespace lookbench::editor {

class ViewportWidget;

class ExportImageDialog : public QDialog {
    Q_OBJECT
public:
    ExportImageDialog(int width, int height, QWidget* parent = nullptr);

    QString path() const;
    void setPath(const QString& path);
    int imageWidth() const;
    int imageHeight() const;
    int supersample() const;
    bool transparent() const;
    void setImageSize(int width, int height);
    void setSupersample(int factor);
    void setTransparent(bool on);

private:
    void browse();
    void updateOptions(); // supersampling and transparency are PNG-only

    QLineEdit* m_path;
    QSpinBox* m_width;
    QSpinBox* m_height;
    QComboBox* m_supersample;
    QCheckBox* m_transparent;
};

// Runs the PNG export the dialog describes with a progress dialog; returns "" or the error
// ("cancelled" when the user cancelled; nothing is written then).
QString runTiledPngExport(QWidget* parent, ViewportWidget* viewport, const QString& path, int width, int height,
                          int supersample, bool transparent);

} // namespace lookbench::editor
