// MainWindow's file operations: material open / save, model and HDRI open, image export, drops.
#include "editor/main_window.h"

#include "editor/document/scene_document.h"
#include "editor/error_out.h"
#include "editor/panels/environment_panel.h"
#include "editor/panels/material_panel.h"
#include "editor/panels/texture_slot_widget.h"
#include "editor/settings/recent_files.h"
#include "editor/viewport/ab_snapshot.h"
#include "editor/viewport/compare_overlay.h"
#include "editor/viewport/model_loader.h"
#include "editor/viewport/viewport_widget.h"
#include "core/data_paths.h"
#include "image/hdr_image.h"

#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QMimeData>
#include <QSaveFile>
#include <QSettings>


namespace lookbench::editor {
namespace {

// Whether `path` lies in the installed (or built) data folders, whose presets are read-only.
bool insideDataFolder(const QString& path)
{
    return isInDataFolders(path.toStdString());
}
} // namespace

bool MainWindow::openMaterial(const QString& path, QString* error)
{
    std::string message;
    std::optional<MaterialDocument> loaded = lookbench::loadMaterial(path.toStdString(), &message);
    if (!loaded) {
        RecentFiles(*m_settings, "materials").remove(path);
        refreshRecentMenu();
        showMessage(QString::fromStdString(message), true);
        return failWith(error, QString::fromStdString(message));
    }
    m_materialFile = *loaded;
    if (insideDataFolder(path)) {
        // A built-in preset is never the open document: the user edits an unsaved copy, and Save asks
        // where it goes.
        m_materialFile.sourcePath.clear();
        m_materialFile.material.name += tr(" (copy)").toStdString();
        m_document->loadMaterial(m_materialFile.material, {});
    } else {
        m_document->loadMaterial(loaded->material, QFileInfo(path).absoluteFilePath());
        RecentFiles(*m_settings, "materials").add(path);
    }
    refreshRecentMenu();
    if (!loaded->missingTextures.empty()) {
        QStringList missing;
        for (const MissingTexture& m : loaded->missingTextures)
            missing << TextureSlotWidget::slotLabel(m.slot) + ": " + QString::fromStdString(m.path + ": " + m.reason);
        showMessage(tr("%1: unreadable textures (kept in the material): %2").arg(QFileInfo(path).fileName(), missing.join(", ")),
                    true);
    } else {
        showMessage(m_document->materialPath().isEmpty()
                        ? tr("Opened a copy of the built-in %1: Save asks where it goes").arg(QFileInfo(path).fileName())
                        : tr("Opened %1").arg(path),
                    false);
    }
    return true;
}

bool MainWindow::saveMaterial(QString* error)
{
    if (m_document->materialPath().isEmpty()) {
        const QString path = QFileDialog::getSaveFileName(this, tr("Save material"), {}, tr("Material (*.json)"));
        if (path.isEmpty())
            return failWith(error, tr("Save cancelled"));
        return saveMaterialAs(path, error);
    }
    return saveMaterialAs(m_document->materialPath(), error);
}

bool MainWindow::saveMaterialAs(const QString& path, QString* error)
{
    if (insideDataFolder(path)) {
        const QString message = tr("%1: the built-in presets are read-only; save the material elsewhere").arg(path);
        showMessage(message, true);
        return failWith(error, message);
    }
    MaterialDocument file = m_materialFile;
    file.material = m_document->scene().material;
    const std::string message = lookbench::saveMaterial(file, path.toStdString());
    if (!message.empty()) {
        showMessage(QString::fromStdString(message), true);
        return failWith(error, QString::fromStdString(message));
    }
    m_materialFile = file;
    m_materialFile.sourcePath = path.toStdString();
    m_document->markSaved(QFileInfo(path).absoluteFilePath());
    RecentFiles(*m_settings, "materials").add(path);
    refreshRecentMenu();
    showMessage(tr("Saved %1").arg(path), false);
    return true;
}

void MainWindow::openModel(const QString& path)
{
    // Recent once it loaded (onModelFinished).
    m_pendingModel = QFileInfo(path).absoluteFilePath();
    m_modelLoader->open(path);
}

void MainWindow::openHdri(const QString& path)
{
    m_environmentPanel->chooseHdri(path);
    m_hdriEdit = m_document->undoStack()->index();
}

void MainWindow::onEnvironmentReady(const QString& path)
{
    if (path == defaultHdriPath())
        return;
    RecentFiles(*m_settings, "hdris").add(path);
    m_environmentPanel->offerHdri(path);
}

void MainWindow::onEnvironmentFailed(const QString& path)
{
    // A file that cannot be loaded joins no list, and the document goes back to the environment on
    // screen: the edit that chose it is undone (Redo tries again).
    RecentFiles(*m_settings, "hdris").remove(path);
    const std::string& wanted = m_document->scene().environment.hdriPath;
    if (QFileInfo(QString::fromStdString(wanted)).absoluteFilePath() == QFileInfo(path).absoluteFilePath() &&
        m_hdriEdit >= 0 && m_document->undoStack()->index() == m_hdriEdit)
        m_document->undoStack()->undo();
    m_hdriEdit = -1;
    m_environmentPanel->forgetHdri(path);
}

void MainWindow::onModelFinished(bool ok)
{
    if (m_pendingModel.isEmpty())
        return;
    if (ok)
        RecentFiles(*m_settings, "models").add(m_pendingModel);
    else
        RecentFiles(*m_settings, "models").remove(m_pendingModel);
    m_pendingModel.clear();
    refreshRecentMenu();
}

bool MainWindow::exportImage(const QString& path, int width, int height, QString* error)
{
    const QString suffix = QFileInfo(path).suffix().toLower();
    if (width <= 0 || height <= 0 || width > 16384 || height > 16384)
        return failWith(error, tr("%1: the size %2 x %3 is outside 1..16384").arg(path).arg(width).arg(height));
    QString message;
    if (suffix == "png") {
        const QImage image = m_viewport->renderDisplayImage(width, height);
        if (image.isNull())
            message = tr("%1: the viewport could not render").arg(path);
        else if (!image.save(path, "PNG"))
            message = tr("%1: could not write the file").arg(path);
    } else if (suffix == "exr") {
        const std::vector<float> pixels = m_viewport->renderHdrImage(width, height);
        if (pixels.size() != size_t(width) * size_t(height) * 3)
            message = tr("%1: the viewport could not render").arg(path);
        else
            message = QString::fromStdString(writeExr(path.toStdString(), width, height, pixels.data(), false,
                                                      {{"lookbench:content", "scene-linear Rec.709"}}));
    } else {
        message = tr("%1: export writes .png (display-encoded) or .exr (scene-linear)").arg(path);
    }
    if (!message.isEmpty()) {
        showMessage(message, true);
        return failWith(error, message);
    }
    showMessage(tr("Exported %1 (%2 x %3)").arg(path).arg(width).arg(height), false);
    return true;
}

bool MainWindow::exportComparison(const QString& path, int width, int height, QString* error)
{
    QString message;
    const AbSnapshot* ab = m_viewport->abSnapshot(); // an A/B comparison is exported as the viewport shows it
    if (m_document->scene().compare.mode == CompareView::Mode::Off && !ab->active())
        message = tr("%1: no comparison to export (choose Wipe or Quad under Display > Compare, or View > Compare A/B)").arg(path);
    else if (width <= 0 || height <= 0 || width > 16384 || height > 16384)
        message = tr("%1: the size %2 x %3 is outside 1..16384").arg(path).arg(width).arg(height);
    else if (QFileInfo(path).suffix().toLower() != "png")
        message = tr("%1: a comparison is exported as .png").arg(path);
    QImage image;
    if (message.isEmpty()) {
        image = m_viewport->renderDisplayImage(width, height); // the renderer draws the panes itself
        if (image.isNull())
            message = tr("%1: the viewport could not render").arg(path);
    }
    if (message.isEmpty()) {
        if (ab->active())
            paintAbLabels(image, m_document->scene(), ab->labelA(), ab->labelB());
        else
            paintCompareLabels(image, m_document->scene());
        QSaveFile file(path);
        if (!file.open(QIODevice::WriteOnly) || !image.save(&file, "PNG") || !file.commit())
            message = tr("%1: could not write the file (%2)").arg(path, file.errorString());
    }
    if (!message.isEmpty()) {
        showMessage(message, true);
        return failWith(error, message);
    }
    showMessage(tr("Exported comparison %1 (%2 x %3)").arg(path).arg(width).arg(height), false);
    return true;
}

void MainWindow::openDroppedFiles(const QStringList& paths)
{
    for (const QString& path : paths) {
        const QString suffix = QFileInfo(path).suffix().toLower();
        if (suffix == "json") {
            if (maybeSave(SaveScope::Material))
                openMaterial(path);
        } else if (suffix == "gltf" || suffix == "glb") {
            openModel(path);
        } else if (suffix == "exr" || suffix == "hdr") {
            openHdri(path);
        } else {
            // Any other image is taken as a base colour map (drop onto a slot to choose another one).
            m_materialPanel->slotWidget(TextureSlot::BaseColor)->tryLoad(path);
        }
    }
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event)
{
    if (event->mimeData()->hasUrls())
        event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event)
{
    QStringList paths;
    for (const QUrl& url : event->mimeData()->urls())
        if (url.isLocalFile())
            paths << url.toLocalFile();
    if (paths.isEmpty())
        return;
    event->acceptProposedAction();
    openDroppedFiles(paths);
}

} // namespace lookbench::editor
