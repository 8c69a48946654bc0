#include "editor/presets/user_preset_library.h"

#include "editor/error_out.h"
#include "material/material_archive.h"

#include <QCoreApplication>
#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QStandardPaths>

namespace lookbench::editor {
namespace {
QString tr(const char* text)
{
    return QCoreApplication::translate("UserPresetLibrary", text);
}

// A name for a hidden sibling folder that nothing else uses.
QString hiddenName(const QString& kind, const QString& id)
{
    return QStringLiteral(".%1-%2-%3").arg(kind, id).arg(QDateTime::currentMSecsSinceEpoch());
}
} // namespace

UserPresetLibrary::UserPresetLibrary(QString folder)
    : m_folder(QDir::cleanPath(QFileInfo(folder.isEmpty() ? defaultFolder() : folder).absoluteFilePath()))
{
}

QString UserPresetLibrary::defaultFolder()
{
    return QDir(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation)).filePath("presets");
}

bool UserPresetLibrary::contains(const QString& path) const
{
    const QString clean = QDir::cleanPath(QFileInfo(path).absoluteFilePath());
    return clean == m_folder || clean.startsWith(m_folder + '/');
}

QString UserPresetLibrary::thumbnailPath(const QString& jsonPath)
{
    return QFileInfo(jsonPath).dir().filePath("thumbnail.png");
}

QString UserPresetLibrary::safeFolderName(const QString& name)
{
    QString out;
    for (const QChar c : name.trimmed()) {
        if (c.isLetterOrNumber())
            out += c.toLower();
        else if (!out.endsWith('_'))
            out += '_';
    }
    while (out.startsWith('_'))
        out.remove(0, 1);
    out.truncate(64);
    while (out.endsWith('_'))
        out.chop(1);
    return out.isEmpty() ? QStringLiteral("preset") : out;
}

QString UserPresetLibrary::freeFolderFor(const QString& base, const QString& except) const
{
    const QDir root(m_folder);
    QString candidate = base;
    for (int n = 2; QFileInfo::exists(root.filePath(candidate)) && candidate != except; ++n)
        candidate = QStringLiteral("%1-%2").arg(base).arg(n);
    return root.filePath(candidate);
}

QString UserPresetLibrary::presetFolderOf(const QString& jsonPath, QString* error) const
{
    const QFileInfo json(jsonPath);
    const QString folder = QDir::cleanPath(json.absolutePath());
    if (json.fileName() != kUserPresetFile || QFileInfo(folder).absolutePath() != m_folder ||
        QFileInfo(folder).fileName().startsWith('.') || !json.isFile()) {
        failWith(error, tr("%1: not a preset of the user library %2").arg(jsonPath, m_folder));
        return {};
    }
    return folder;
}

QString UserPresetLibrary::save(MaterialDocument document, const QString& name, const PresetMetadata& metadata,
                                QString* error) const
{
    const QString trimmed = name.trimmed();
    if (trimmed.isEmpty()) {
        failWith(error, tr("a preset needs a name"));
        return {};
    }
    if (!QDir().mkpath(m_folder)) {
        failWith(error, tr("%1: cannot create the preset library folder").arg(m_folder));
        return {};
    }
    document.material.name = trimmed.toStdString();
    setPresetMetadata(document, metadata);
    const QString id = safeFolderName(trimmed);
    const QString staging = QDir(m_folder).filePath(hiddenName("saving", id));
    const std::string message = exportMaterialFolder(document, staging.toStdString());
    QString target;
    if (message.empty()) {
        target = freeFolderFor(id);
        // The preset appears whole or not at all.
        if (!QDir().rename(staging, target))
            failWith(error, tr("%1: cannot move the new preset into place").arg(target));
        else
            return QDir(target).filePath(kUserPresetFile);
    } else { // the message names the hidden staging folder: name the preset's instead
        failWith(error, QString::fromStdString(message).replace(staging, QDir(m_folder).filePath(id)));
    }
    QDir(staging).removeRecursively();
    return {};
}

QString UserPresetLibrary::rename(const QString& jsonPath, const QString& newName, QString* error) const
{
    const QString folder = presetFolderOf(jsonPath, error);
    if (folder.isEmpty())
        return {};
    const QString trimmed = newName.trimmed();
    if (trimmed.isEmpty()) {
        failWith(error, tr("a preset needs a name"));
        return {};
    }
    std::string message;
    std::optional<MaterialDocument> document = loadMaterial(jsonPath.toStdString(), &message);
    if (!document) {
        failWith(error, QString::fromStdString(message));
        return {};
    }
    const std::string oldName = document->material.name;
    const QString target = freeFolderFor(safeFolderName(trimmed), QFileInfo(folder).fileName());
    // Two atomic steps, each leaving a whole preset: the name inside, then the folder's name.
    document->material.name = trimmed.toStdString();
    if (message = saveMaterial(*document, jsonPath.toStdString()); !message.empty()) {
        failWith(error, QString::fromStdString(message));
        return {};
    }
    if (target == folder)
        return jsonPath;
    if (!QDir().rename(folder, target)) {
        document->material.name = oldName;
        saveMaterial(*document, jsonPath.toStdString()); // back to where it was
        failWith(error, tr("%1: cannot rename the preset folder to %2").arg(folder, QFileInfo(target).fileName()));
        return {};
    }
    return QDir(target).filePath(kUserPresetFile);
}

bool UserPresetLibrary::remove(const QString& jsonPath, QString* error) const
{
    const QString folder = presetFolderOf(jsonPath, error);
    if (folder.isEmpty())
        return false;
    if (QFileInfo(folder).isSymLink()) { // a link the user made: the link goes, never what it points at
        if (!QFile::remove(folder))
            return failWith(error, tr("%1: cannot delete the link").arg(folder));
        return true;
    }
    const QString hidden = QDir(m_folder).filePath(hiddenName("deleting", QFileInfo(folder).fileName()));
    if (!QDir().rename(folder, hidden))
        return failWith(error, tr("%1: cannot delete the preset").arg(folder));
    // Gone from the library now; what the removal leaves behind is hidden and skipped.
    QDir(hidden).removeRecursively();
    return true;
}

} // namespace lookbench::editor
