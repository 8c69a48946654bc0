// The HDRI browser dock's wiring: a click opens the HDRI as File > Open HDRI does (one undoable look
// edit; a file that fails to load is undone again by onEnvironmentFailed), the recent list follows
// what loaded, and the Environment panel's Browse... shows the dock.
#include "editor/main_window.h"

#include "editor/panels/environment_panel.h"
#include "editor/panels/hdri_browser_panel.h"
#include "editor/viewport/environment_loader.h"

#include <QDockWidget>

namespace lookbench::editor {

void MainWindow::buildHdriBrowser(QDockWidget* besides)
{
    m_hdriBrowser = new HdriBrowserPanel(m_document, *m_settings);
    m_hdriBrowserDock = addDock(m_hdriBrowser, tr("HDRIs"), "hdriBrowserDock", Qt::RightDockWidgetArea);
    tabifyDockWidget(besides, m_hdriBrowserDock);
    connect(m_hdriBrowser, &HdriBrowserPanel::hdriChosen, this, &MainWindow::openHdri);
    // Queued: the recent list is updated by onEnvironmentReady / onEnvironmentFailed, connected later.
    connect(m_environmentLoader, &EnvironmentLoader::environmentReady, m_hdriBrowser, &HdriBrowserPanel::refreshRecent,
            Qt::QueuedConnection);
    connect(m_environmentLoader, &EnvironmentLoader::environmentFailed, m_hdriBrowser,
            &HdriBrowserPanel::refreshRecent, Qt::QueuedConnection);
    connect(m_environmentPanel, &EnvironmentPanel::browseHdrisRequested, this, [this] {
        m_hdriBrowserDock->show();
        m_hdriBrowserDock->raise();
    });
}

} // namespace lookbench::editor
