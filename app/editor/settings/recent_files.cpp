#include "editor/settings/recent_files.h"

#include <QFileInfo>

namespace lookbench::editor {

RecentFiles::RecentFiles(QSettings& settings, const QString& group)
    : m_settings(settings), m_key(QStringLiteral("recent/") + group)
{
}

QStringList RecentFiles::files() const
{
    return m_settings.value(m_key).toStringList();
}

void RecentFiles::add(const QString& path)
{
    const QString absolute = QFileInfo(path).absoluteFilePath();
    QStringList list = files();
    list.removeAll(absolute);
    list.prepend(absolute);
    while (list.size() > kMaxRecentFiles)
        list.removeLast();
    store(list);
}

void RecentFiles::remove(const QString& path)
{
    QStringList list = files();
    list.removeAll(QFileInfo(path).absoluteFilePath());
    store(list);
}

void RecentFiles::clear()
{
    store({});
}

void RecentFiles::store(const QStringList& files)
{
    m_settings.setValue(m_key, files);
    m_settings.sync();
}

} // namespace lookbench::editor
