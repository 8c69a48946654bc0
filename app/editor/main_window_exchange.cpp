// MainWindow's material exchange: export as glTF 2.0 (.gltf or .glb), MaterialX, an archive or a folder; import from
// glTF or an archive into the user's data folder, opened as an unsaved material (Save asks where it goes).
#include "editor/main_window.h"

#include "core/data_paths.h"
#include "editor/document/scene_document.h"
#include "editor/error_out.h"
#include "gltf/material_gltf.h"
#include "material/material_archive.h"
#include "material/materialx_export.h"

#include <QDateTime>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QInputDialog>
#include <QStandardPaths>

namespace lookbench::editor {
bool MainWindow::exportMaterialTo(const QString& path, QString* error)
{
    if (isInDataFolders(path.toStdString())) {
        const QString message = tr("%1: the built-in presets are read-only; export the material elsewhere").arg(path);
        showMessage(message, true);
        return failWith(error, message);
    }
    MaterialDocument file = m_materialFile;
    file.material = m_document->scene().material;
    const QString suffix = QFileInfo(path).suffix().toLower();
    const std::filesystem::path out = path.toStdString();
    std::vector<std::string> notes;
    const std::string message = suffix == "gltf"   ? exportMaterialGltf(file, out)
                                : suffix == "glb"  ? exportMaterialGlb(file, out)
                                : suffix == "mtlx" ? exportMaterialX(file, out, &notes)
                                : suffix == "zip"  ? exportMaterialArchive(file, out)
                                                   : exportMaterialFolder(file, out);
    if (!message.empty()) {
        showMessage(QString::fromStdString(message), true);
        return failWith(error, QString::fromStdString(message));
    }
    QString shown = tr("Exported %1 to %2").arg(QString::fromStdString(file.material.name), path);
    if (!notes.empty())
        shown +=
            tr(" (%n setting(s) without a MaterialX input kept as lookbench_* attributes)", nullptr, int(notes.size()));
    showMessage(shown, false);
    return true;
}

void MainWindow::chooseAndExportMaterial(const QString& filters)
{
    QString selected;
    QString path = QFileDialog::getSaveFileName(this, tr("Export material"), {}, filters, &selected);
    if (path.isEmpty())
        return;
    // "glTF 2.0 binary (*.glb)" -> ".glb": a name typed without a suffix would otherwise be a folder.
    const QString wanted = selected.section("(*", 1).section(")", 0, 0);
    if (!wanted.isEmpty() && QFileInfo(path).suffix().isEmpty())
        path += wanted;
    exportMaterialTo(path);
}

bool MainWindow::importMaterialFrom(const QString& path, int materialIndex, QString* error)
{
    // Imported textures need a home that outlives the session: the user's data folder, one folder
    // per import so two imports never share files.
    const QString stamp = QDateTime::currentDateTime().toString("yyyyMMdd-hhmmss-zzz");
    const QString folder = QDir(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation))
                               .filePath("imported/" + QFileInfo(path).completeBaseName() + "-" + stamp);
    std::string message;
    const bool gltf = path.endsWith(".gltf", Qt::CaseInsensitive) || path.endsWith(".glb", Qt::CaseInsensitive);
    std::optional<MaterialDocument> imported =
        gltf ? importGltfMaterial(path.toStdString(), materialIndex, &message, folder.toStdString())
             : importMaterialArchive(path.toStdString(), folder.toStdString(), &message);
    if (!imported) {
        showMessage(QString::fromStdString(message), true);
        return failWith(error, QString::fromStdString(message));
    }
    if (!maybeSave(SaveScope::Material))
        return failWith(error, tr("Import cancelled"));
    m_materialFile = *imported;
    m_materialFile.sourcePath.clear();
    m_document->loadMaterial(imported->material, {});
    showMessage(tr("Imported %1 from %2: Save asks where it goes")
                    .arg(QString::fromStdString(imported->material.name), QFileInfo(path).fileName()),
                false);
    return true;
}

void MainWindow::chooseAndImportMaterial()
{
    const QString path = QFileDialog::getOpenFileName(this, tr("Import material"), {},
                                                      tr("glTF or material archive (*.gltf *.glb *.zip)"));
    if (!path.isEmpty())
        importMaterialChoosing(path);
}

void MainWindow::importMaterialChoosing(const QString& path)
{
    int index = 0;
    if (!path.endsWith(".zip", Qt::CaseInsensitive)) {
        std::string message;
        const auto names = gltfMaterialNames(path.toStdString(), &message);
        if (!names) {
            showMessage(QString::fromStdString(message), true);
            return;
        }
        if (names->empty()) {
            showMessage(tr("%1: the file has no materials").arg(path), true);
            return;
        }
        if (names->size() > 1) {
            QStringList items;
            for (size_t i = 0; i < names->size(); ++i)
                items << ((*names)[i].empty() ? tr("Material %1 (unnamed)").arg(i) : QString::fromStdString((*names)[i]));
            bool ok = false;
            const QString chosen = QInputDialog::getItem(this, tr("Import material"),
                                                         tr("%1 has %2 materials:").arg(QFileInfo(path).fileName()).arg(items.size()),
                                                         items, 0, false, &ok);
            if (!ok)
                return;
            index = int(items.indexOf(chosen));
        }
    }
    importMaterialFrom(path, index);
}

} // namespace lookbench::editor
