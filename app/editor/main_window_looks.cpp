// MainWindow's look files (.lookbench): environment, light, objects, display, comparison, options and
// camera, with a reference to the material (renderer/scene/look_file.h).
#include "editor/main_window.h"

#include "editor/document/scene_document.h"
#include "editor/error_out.h"
#include "editor/panels/display_panel.h"
#include "editor/settings/recent_files.h"
#include "editor/viewport/viewport_widget.h"
#include "scene/look_file.h"

#include <QFileDialog>
#include <QFileInfo>
#include <QSettings>

namespace lookbench::editor {
void MainWindow::connectOcioConfig()
{
    m_viewport->setOcioConfig(m_displayPanel->ocioConfig());
    connect(m_displayPanel, &DisplayPanel::ocioConfigChanged, m_viewport, &ViewportWidget::setOcioConfig);
    // Remembered for the next session's untitled look; "" is $OCIO (or the shipped config).
    connect(m_document, &SceneDocument::ocioConfigPathChanged, this,
            [this](const QString& path) { m_settings->setValue("display/ocioConfig", path); });
    m_document->restoreOcioConfigPath(m_settings->value("display/ocioConfig").toString());
}

bool MainWindow::openLook(const QString& path, QString* error)
{
    std::string message;
    std::optional<LookDocument> loaded = lookbench::loadLook(path.toStdString(), &message);
    if (!loaded) {
        showMessage(QString::fromStdString(message), true);
        return failWith(error, QString::fromStdString(message));
    }
    m_lookFile = *loaded;
    m_document->loadLook(loaded->scene, QFileInfo(path).absoluteFilePath(),
                         QString::fromStdString(loaded->ocioConfigPath));
    RecentFiles(*m_settings, "looks").add(path);
    showMessage(tr("Opened look %1").arg(path), false);
    // The look names its material; a material with unsaved edits is asked about first.
    const QString material = QString::fromStdString(loaded->materialPath);
    if (!material.isEmpty() && QFileInfo(material).absoluteFilePath() != m_document->materialPath() &&
        maybeSave(SaveScope::Material)) {
        QString materialError;
        if (!openMaterial(material, &materialError))
            showMessage(tr("%1: its material could not be opened: %2").arg(QFileInfo(path).fileName(), materialError),
                        true);
    }
    return true;
}

bool MainWindow::saveLook(QString* error)
{
    if (m_document->lookPath().isEmpty()) {
        const QString path = QFileDialog::getSaveFileName(this, tr("Save look"), {}, tr("Look (*.lookbench)"));
        if (path.isEmpty())
            return failWith(error, tr("Save cancelled"));
        return saveLookAs(path, error);
    }
    return saveLookAs(m_document->lookPath(), error);
}

bool MainWindow::saveLookAs(const QString& path, QString* error)
{
    LookDocument file = m_lookFile;
    file.scene = m_document->scene();
    file.materialPath = m_document->materialPath().toStdString();
    file.ocioConfigPath = m_document->ocioConfigPath().toStdString();
    const std::string message = lookbench::saveLook(file, path.toStdString());
    if (!message.empty()) {
        showMessage(QString::fromStdString(message), true);
        return failWith(error, QString::fromStdString(message));
    }
    m_lookFile = file;
    m_lookFile.sourcePath = path.toStdString();
    m_document->markLookSaved(QFileInfo(path).absoluteFilePath());
    RecentFiles(*m_settings, "looks").add(path);
    showMessage(m_document->materialPath().isEmpty()
                    ? tr("Saved look %1 (the material is unsaved: the look names none until it is saved)").arg(path)
                    : tr("Saved look %1").arg(path),
                false);
    return true;
}

} // namespace lookbench::editor
