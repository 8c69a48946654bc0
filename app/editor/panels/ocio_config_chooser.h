#pragma once
// The Display panel's OCIO config row (issue 18): which config is in use ($OCIO, or the shipped one,
// unless the look names a file), "Choose..." to pick a .ocio file and "Use $OCIO / built-in" to go
// back. The choice is the look's (SceneDocument::ocioConfigPath: saved with it, undoable). A config
// that fails to load is an error under the row naming the file and OCIO's reason; the config in use
// stays, so the display keeps working.

#include <QWidget>

#include <memory>

class QLabel;
class QPushButton;

namespace lookbench {
class OcioConfig;
}

namespace lookbench::editor {

class SceneDocument;

class OcioConfigChooser : public QWidget {
    Q_OBJECT
public:
    // `startup`: OcioConfig::startup()'s config (may be null), used while the look names none.
    OcioConfigChooser(SceneDocument* document, std::shared_ptr<const OcioConfig> startup, QWidget* parent = nullptr);

    std::shared_ptr<const OcioConfig> current() const { return m_current; }
    // Loads `path`; when it loads, it becomes the look's config (one undo entry, with the display
    // and view moved to the config's defaults if it lacks the current ones). Else false, the error shown.
    bool chooseFile(const QString& path);
    void useDefault(); // back to $OCIO / the shipped config
    QString errorText() const;
    QLabel* sourceLabel() const { return m_source; }

signals:
    void configChanged(std::shared_ptr<const OcioConfig> config);

private:
    void onPathChanged(const QString& path);
    // `path` ("" = the default) as the look's config, in one undo entry with the display, view and
    // look moved to `config`'s defaults where it lacks them.
    void record(const QString& path, const OcioConfig& config);
    void showError(const QString& text);
    void refreshLabel();

    SceneDocument* m_document;
    std::shared_ptr<const OcioConfig> m_startup;
    std::shared_ptr<const OcioConfig> m_current;
    std::shared_ptr<const OcioConfig> m_loaded; // the last file loaded by chooseFile, reused when recorded
    QLabel* m_source;
    QLabel* m_error;
    QPushButton* m_choose;
    QPushButton* m_reset;
};

} // namespace lookbench::editor
