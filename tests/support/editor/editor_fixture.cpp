#include "support/editor/editor_fixture.h"

#include "editor/document/scene_document.h"
#include "editor/main_window.h"
#include "editor/viewport/environment_loader.h"
#include "editor/viewport/viewport_widget.h"

#include <QSettings>
#include <QTest>
#include <QUndoStack>

namespace lookbench::test {

using editor::MainWindow;

EditorFixture::EditorFixture()
    : m_settings(std::make_shared<QSettings>(m_dir.filePath("settings.ini"), QSettings::IniFormat))
{
    if (!m_dir.isValid())
        qFatal("no temporary folder for the editor's settings: %s", qPrintable(m_dir.errorString()));
}

EditorFixture::~EditorFixture() = default;

bool EditorFixture::show(QSize size)
{
    m_window.reset(); // one window on the settings at a time, as when a user reopens the editor
    m_window = std::make_unique<MainWindow>(nullptr, m_settings);
    m_window->setSavePrompt([](const QString&) { return QMessageBox::Discard; });
    if (!size.isEmpty())
        m_window->resize(size);
    m_window->show();
    return QTest::qWaitForWindowExposed(m_window.get());
}

bool EditorFixture::waitForRenderer(int timeoutMs)
{
    if (QTest::qWaitFor([&] { return viewport()->rendererReady(); }, timeoutMs))
        return true;
    qWarning("the viewport has no renderer after %d ms", timeoutMs);
    return false;
}

bool EditorFixture::waitForEnvironment(int timeoutMs)
{
    const auto baked = [&] { return viewport()->hasEnvironment() && !m_window->environmentLoader()->isBusy(); };
    if (QTest::qWaitFor(baked, timeoutMs))
        return true;
    qWarning("the environment is not baked after %d ms", timeoutMs);
    return false;
}

void EditorFixture::closeWindow()
{
    m_window.reset();
}

editor::SceneDocument* EditorFixture::document() const
{
    return m_window->document();
}

editor::ViewportWidget* EditorFixture::viewport() const
{
    return m_window->viewport();
}

void EditorFixture::undoAll()
{
    while (document()->undoStack()->canUndo())
        document()->undoStack()->undo();
}

HdrFrame EditorFixture::renderHdr(int width, int height)
{
    HdrFrame f{width, height, viewport()->renderHdrImage(width, height)};
    if (f.rgb.size() != size_t(width) * size_t(height) * 3)
        qFatal("renderHdrImage(%d, %d) returned %zu floats", width, height, f.rgb.size());
    return f;
}

EditorFrame EditorFixture::renderDisplay(int width, int height)
{
    EditorFrame f;
    f.display = viewport()->renderDisplayImage(width, height).convertToFormat(QImage::Format_RGB888);
    f.hdr = lastHdrFrame();
    if (f.display.size() != QSize(width, height) || f.hdr.width != width || f.hdr.height != height ||
        f.hdr.rgb.size() != size_t(width) * size_t(height) * 3)
        qFatal("render %dx%d gave an image of %dx%d and an HDR frame of %dx%d", width, height, f.display.width(),
               f.display.height(), f.hdr.width, f.hdr.height);
    return f;
}

HdrFrame EditorFixture::lastHdrFrame() const
{
    HdrFrame f;
    f.rgb = viewport()->lastHdrFrame(&f.width, &f.height);
    return f;
}

} // namespace lookbench::test
