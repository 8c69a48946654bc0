#pragma once
// The File > Open Recent list, kept in QSettings between runs: most recent first, no duplicates,
// at most kMaxRecentFiles entries.

#include <QSettings>
#include <QStringList>

namespace lookbench::editor {

class RecentFiles {
public:
    static constexpr int kMaxRecentFiles = 10;
    // `group` separates lists (materials, models, HDRIs) in the same settings file.
    RecentFiles(QSettings& settings, const QString& group);

    QStringList files() const;
    void add(const QString& path);    // stored as an absolute path
    void remove(const QString& path); // e.g. when opening it failed
    void clear();

private:
    void store(const QStringList& files);
    QSettings& m_settings;
    QString m_key;
};

} // namespace lookbench::editor
