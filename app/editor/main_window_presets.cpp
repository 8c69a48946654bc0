// MainWindow's user preset library (issue 18): File > Save as preset... and the Presets dock's
// button write the material with its textures into the user's data folder; renaming or deleting
// the preset that is the open document keeps the document honest (reopened, or made unsaved).
#include "editor/main_window.h"

#include "editor/document/scene_document.h"
#include "editor/error_out.h"
#include "editor/panels/preset_library_panel.h"
#include "editor/presets/save_preset_dialog.h"

#include "material/material_archive.h"

#include <QDateTime>
#include <QDir>
#include <QFileInfo>
#include <QStandardPaths>

namespace lookbench::editor {

void MainWindow::connectPresetLibrary(PresetLibraryPanel* panel)
{
    m_presetPanel = panel;
    connect(panel, &PresetLibraryPanel::saveAsPresetRequested, this, &MainWindow::chooseAndSaveAsPreset);
    auto isOpen = [this](const QString& jsonPath) {
        return !m_document->materialPath().isEmpty() &&
               QFileInfo(jsonPath).absoluteFilePath() == m_document->materialPath();
    };
    // The open preset with unsaved edits: asked first (Save writes them into the preset).
    panel->setBeforeUserPresetChange([this, isOpen](const QString& jsonPath) {
        return !isOpen(jsonPath) || maybeSave(SaveScope::Material);
    });
    connect(panel, &PresetLibraryPanel::userPresetRenamed, this, [this, isOpen](const QString& from, const QString& to) {
        if (isOpen(from))
            openMaterial(to); // its name and its texture paths changed with it
    });
    connect(panel, &PresetLibraryPanel::userPresetAboutToBeDeleted, this, [this, isOpen](const QString& path) {
        if (isOpen(path))
            keepOpenMaterialAsCopy(path);
    });
    // Saving over a user preset refreshes its tile (its thumbnail is older than it now).
    connect(m_document, &SceneDocument::modifiedChanged, this, [this] {
        if (const UserPresetLibrary* library = m_presetPanel->userLibrary();
            library && !m_document->isMaterialModified() && library->contains(m_document->materialPath()))
            m_presetPanel->reloadUserPresets();
    });
}

void MainWindow::keepOpenMaterialAsCopy(const QString& jsonPath)
{
    // The document outlives its file: it and its textures are copied where imports go, and it
    // becomes an unsaved material, so the textures it shows do not vanish with the preset.
    const QString stamp = QDateTime::currentDateTime().toString("yyyyMMdd-hhmmss-zzz");
    const QString folder =
        QDir(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation))
            .filePath("imported/" + QFileInfo(QFileInfo(jsonPath).absolutePath()).fileName() + "-" + stamp);
    MaterialDocument file = m_materialFile;
    file.material = m_document->scene().material;
    std::string message = exportMaterialFolder(file, folder.toStdString());
    std::optional<MaterialDocument> copy;
    if (message.empty())
        copy = importMaterialFolder(folder.toStdString(), &message);
    if (!copy) {
        showMessage(tr("The open preset is being deleted and its material could not be kept: %1")
                        .arg(QString::fromStdString(message)),
                    true);
        return;
    }
    m_materialFile = *copy;
    m_materialFile.sourcePath.clear();
    m_document->loadMaterial(copy->material, {});
    showMessage(tr("The open preset was deleted: the material is now unsaved (its textures kept in %1), Save asks "
                   "where it goes")
                    .arg(folder),
                false);
}

bool MainWindow::saveAsPreset(const QString& name, const PresetMetadata& metadata, QString* error)
{
    const UserPresetLibrary* library = m_presetPanel ? m_presetPanel->userLibrary() : nullptr;
    if (!library)
        return failWith(error, tr("No user preset library"));
    MaterialDocument file = m_materialFile;
    file.material = m_document->scene().material;
    QString message;
    const QString path = library->save(file, name, metadata, &message);
    if (path.isEmpty()) {
        showMessage(message, true);
        return failWith(error, message);
    }
    m_presetPanel->reloadUserPresets();
    showMessage(tr("Saved the preset \"%1\" in %2").arg(name.trimmed(), QFileInfo(path).absolutePath()), false);
    return true;
}

void MainWindow::chooseAndSaveAsPreset()
{
    MaterialDocument file = m_materialFile;
    SavePresetDialog dialog(QString::fromStdString(m_document->scene().material.name), presetMetadata(file), this);
    if (dialog.exec() == QDialog::Accepted)
        saveAsPreset(dialog.name(), dialog.metadata());
}

} // namespace lookbench::editor
