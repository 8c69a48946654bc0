#pragma once
// Environment dock: built-in HDRIs plus Open..., rotation, exposure, intensity and background mode.
// The bake itself runs elsewhere (EnvironmentLoader); this panel shows its progress and errors.

#include "editor/document/scene_parts.h"

#include <QStringList>
#include <QWidget>

class QCheckBox;
class QComboBox;
class QLabel;
class QProgressBar;

namespace lookbench::editor {

class ColorButton;
class FloatControl;
class SceneDocument;

// The HDRIs shipped in resources/hdri/ (absolute paths, sorted); empty when no data folder is found.
QStringList builtInHdris();
// What an empty EnvironmentSettings::hdriPath means: resources/hdri/studio.exr (or the first shipped).
QString defaultHdriPath();

class EnvironmentPanel : public QWidget {
    Q_OBJECT
public:
    EnvironmentPanel(SceneDocument* document, QWidget* parent = nullptr);

    // Sets the document's HDRI (undoable); the bake follows through the document's change signal.
    void chooseHdri(const QString& path);
    // Offers `path` in the HDRI list (recent files), or takes it out again (a file that failed to load).
    void offerHdri(const QString& path);
    void forgetHdri(const QString& path);
    // Bake feedback: percent in [0, 100]; text names the file (and the error, if any).
    void showBakeProgress(const QString& text, int percent);
    void showBakeFinished(const QString& text, bool ok);
    // Issue 22: the sun the loaded HDRI has (direction, size, colour) or why it has none.
    void showSunDetection(const QString& text, bool found);

    QComboBox* hdriBox() const { return m_hdri; }
    QComboBox* backgroundBox() const { return m_background; }
    FloatControl* rotation() const { return m_rotation; }
    FloatControl* exposure() const { return m_exposure; }
    FloatControl* intensity() const { return m_intensity; }
    QProgressBar* progressBar() const { return m_progress; }
    QString statusText() const;
    QCheckBox* splitSunBox() const { return m_splitSun; }
    QCheckBox* sunShadowsBox() const { return m_sunShadows; }
    QCheckBox* sampledSpecularBox() const { return m_sampledSpecular; }
    QString sunText() const;

signals:
    void openHdriRequested(); // the main window owns file dialogs and recent files
    void browseHdrisRequested(); // "Browse...": show the HDRI browser dock

private:
    void refresh(SceneParts parts);
    SceneDocument* m_document;
    QComboBox* m_hdri;
    QComboBox* m_background;
    FloatControl* m_rotation;
    FloatControl* m_exposure;
    FloatControl* m_intensity;
    FloatControl* m_blur;
    ColorButton* m_backgroundColor;
    QProgressBar* m_progress;
    QLabel* m_status;
    QCheckBox* m_splitSun;   // issue 22: EnvironmentSettings::splitSun
    QCheckBox* m_sunShadows; // EnvironmentSettings::sunShadows
    QLabel* m_sun;           // the detection's result
    QCheckBox* m_sampledSpecular; // RenderOptions::sampledSpecular
};

} // namespace lookbench::editor
