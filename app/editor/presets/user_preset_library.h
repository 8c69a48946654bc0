#pragma once
// The user's own presets (issue 18): one folder per preset under <AppDataLocation>/presets,
//   <id>/material.json      the material, texture paths relative to it
//   <id>/textures/<slot>.*  copies of its textures
//   <id>/thumbnail.png      its thumbnail under the reference rig (written by the Presets dock)
// <id> is the preset's name made safe for a file name. A preset appears or disappears in one
// rename of its folder: it is written into a hidden staging folder first, and deleting renames it
// to a hidden folder before removing it. Nothing outside the library folder is ever written.

#include "material/preset_library.h"

#include <QString>

#include <vector>

namespace lookbench::editor {

class UserPresetLibrary {
public:
    // `folder` empty: defaultFolder().
    explicit UserPresetLibrary(QString folder = {});
    static QString defaultFolder(); // <QStandardPaths::AppDataLocation>/presets

    const QString& folder() const { return m_folder; }
    std::vector<PresetEntry> presets() const { return userPresetsIn(m_folder.toStdString()); }
    // Whether `path` lies inside the library folder (a user preset's file, or the folder itself).
    bool contains(const QString& path) const;
    static QString thumbnailPath(const QString& jsonPath); // <its folder>/thumbnail.png

    // A folder name for `name`: letters and digits kept (any script), everything else one '_',
    // at most 64 characters, "preset" when nothing is left.
    static QString safeFolderName(const QString& name);

    // Writes `document` (its textures copied into the preset) as a new preset called `name` with
    // `metadata`. A folder of that name already there gets "-2", "-3"... Returns the new
    // material.json, or "" with *error ("<folder>: <reason>", or the missing texture named).
    QString save(MaterialDocument document, const QString& name, const PresetMetadata& metadata, QString* error) const;
    // Gives the preset at `jsonPath` the name `newName`: the document's name field (rewritten
    // atomically) and its folder (one rename). Returns the new material.json, or "" with *error;
    // on failure the preset is as it was.
    QString rename(const QString& jsonPath, const QString& newName, QString* error) const;
    // Deletes the preset at `jsonPath` with its textures and thumbnail. Refuses anything that is not
    // a preset folder of this library.
    bool remove(const QString& jsonPath, QString* error) const;

private:
    // The preset folder of `jsonPath` when it is one of this library's, else "" with *error set.
    QString presetFolderOf(const QString& jsonPath, QString* error) const;
    // <folder>/<base>, or <base>-2, -3 ... whichever does not exist yet.
    QString freeFolderFor(const QString& base, const QString& except = {}) const;

    QString m_folder;
};

} // namespace lookbench::editor
