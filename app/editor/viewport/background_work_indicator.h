#pragma once
// The status bar's indicator of the viewport's background work (issue 22: the model's ground
// occlusion bake): a label and a progress bar, shown only while a bake runs, like the environment
// bake's progress in its panel. It writes nothing to the message log: a drag starts a bake per step.

#include <QWidget>

class QLabel;
class QProgressBar;

namespace lookbench::editor {

class ViewportWidget;

class BackgroundWorkIndicator : public QWidget {
    Q_OBJECT
public:
    explicit BackgroundWorkIndicator(ViewportWidget* viewport, QWidget* parent = nullptr);
    QString text() const;
    int percent() const; // -1 while no bake runs (the last one's end may still be shown)

private:
    void show(const QString& text, int percent);
    QLabel* m_label;
    QProgressBar* m_progress;
};

} // namespace lookbench::editor
