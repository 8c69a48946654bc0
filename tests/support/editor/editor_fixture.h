#pragma once
// The editor fixture of the widget tests: the main window as a user opens it, on settings of its
// own (an INI file in a temporary folder, so the user's are never read or written), with unsaved
// changes discarded without a dialog, and frames read back from its viewport. Links lookbench_editor,
// so only the app tests use it (lookbench_editor_test_support).

#include "support/hdr_frame.h"

#include <QImage>
#include <QSize>
#include <QString>
#include <QTemporaryDir>

#include <memory>

class QSettings;

namespace lookbench::editor {
class MainWindow;
class SceneDocument;
class ViewportWidget;
} // namespace lookbench::editor

namespace lookbench::test {

// A frame rendered off screen by the viewport: the display image (RGB888) and its HDR image.
struct EditorFrame {
    QImage display;
    HdrFrame hdr;
};

class EditorFixture {
public:
    EditorFixture();
    ~EditorFixture();

    // Makes the main window (resized to `size` unless it is empty), shows it and waits until it is
    // exposed. The steps return false (and say why) on a timeout: QVERIFY(editor.open()).
    bool show(QSize size = {});
    // Waits until the viewport has its renderer, then until the environment is baked and on screen.
    bool waitForRenderer(int timeoutMs = 30000);
    bool waitForEnvironment(int timeoutMs = 180000);
    // All three: what a test of the drawn viewport waits for first.
    bool open(QSize size = {}) { return show(size) && waitForRenderer() && waitForEnvironment(); }
    // Destroys the window; the settings stay, for a show() that reopens it.
    void closeWindow();

    editor::MainWindow* window() const { return m_window.get(); }
    editor::SceneDocument* document() const;
    editor::ViewportWidget* viewport() const;
    const std::shared_ptr<QSettings>& settings() const { return m_settings; }
    // A path in the fixture's temporary folder.
    QString filePath(const QString& name) const { return m_dir.filePath(name); }

    void undoAll();
    // The current scene rendered off screen at width x height device pixels; aborts the test
    // binary when the viewport returns another size (nothing after it could be read).
    HdrFrame renderHdr(int width, int height);
    EditorFrame renderDisplay(int width, int height);
    // The last frame the viewport showed, scene-linear, at its device-pixel size.
    HdrFrame lastHdrFrame() const;

private:
    QTemporaryDir m_dir;
    std::shared_ptr<QSettings> m_settings;
    std::unique_ptr<editor::MainWindow> m_window;
};

} // namespace lookbench::test
