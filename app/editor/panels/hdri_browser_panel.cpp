#include "editor/panels/hdri_browser_panel.h"

#include "editor/document/scene_document.h"
#include "editor/hdri/hdri_thumbnail.h"
#include "editor/hdri/hdri_thumbnail_loader.h"
#include "editor/panels/environment_panel.h"
#include "editor/settings/recent_files.h"

#include <QComboBox>
#include <QDateTime>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPixmap>
#include <QPushButton>
#include <QSettings>
#include <QSignalBlocker>
#include <QStandardPaths>
#include <QVBoxLayout>

namespace lookbench::editor {
namespace {

constexpr char kFolderKey[] = "hdriBrowser/folder";

QString absolute(const QString& path)
{
    return QFileInfo(path).absoluteFilePath();
}

} // namespace

QString HdriBrowserPanel::defaultCacheFolder()
{
    return QStandardPaths::writableLocation(QStandardPaths::CacheLocation) + "/hdri-thumbnails";
}

QStringList HdriBrowserPanel::hdrisIn(const QString& folder)
{
    QStringList result;
    if (folder.isEmpty())
        return result;
    const QDir dir(folder);
    for (const QFileInfo& info : dir.entryInfoList({"*.hdr", "*.exr"}, QDir::Files, QDir::Name | QDir::IgnoreCase))
        result << info.absoluteFilePath();
    return result;
}

HdriBrowserPanel::HdriBrowserPanel(SceneDocument* document, QSettings& settings, QString cacheFolder, QWidget* parent)
    : QWidget(parent), m_document(document), m_settings(settings),
      m_loader(new HdriThumbnailLoader(std::move(cacheFolder), kThumbnailWidth, this)), m_search(new QLineEdit(this)),
      m_groups(new QComboBox(this)), m_folderButton(new QPushButton(tr("Folder..."), this)), m_folderLabel(new QLabel(this)),
      m_list(new QListWidget(this)), m_pendingImage(hdriPendingImage(kThumbnailWidth)),
      m_brokenImage(hdriBrokenImage(kThumbnailWidth))
{
    m_search->setObjectName("hdriSearch");
    m_search->setPlaceholderText(tr("Search by name"));
    m_search->setClearButtonEnabled(true);
    m_groups->setObjectName("hdriGroups");
    m_groups->addItem(tr("All"), int(BuiltIn | Recent | Folder));
    m_groups->addItem(tr("Built-in"), int(BuiltIn));
    m_groups->addItem(tr("Recent"), int(Recent));
    m_groups->addItem(tr("Folder"), int(Folder));
    m_folderButton->setObjectName("hdriFolder");
    m_folderButton->setToolTip(tr("Choose a folder whose .hdr and .exr files are listed here"));
    m_folderLabel->setWordWrap(true);
    m_folderLabel->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_list->setObjectName("hdriList");
    m_list->setViewMode(QListView::IconMode);
    m_list->setIconSize(QSize(kThumbnailWidth, kThumbnailWidth / 2));
    m_list->setGridSize(QSize(kThumbnailWidth + 12, kThumbnailWidth / 2 + 2 * fontMetrics().height() + 8));
    m_list->setResizeMode(QListView::Adjust);
    m_list->setMovement(QListView::Static);
    m_list->setUniformItemSizes(true);
    m_list->setWordWrap(true);
    m_list->setTextElideMode(Qt::ElideMiddle);
    m_list->setSelectionMode(QAbstractItemView::SingleSelection);

    auto* top = new QHBoxLayout;
    top->addWidget(m_search, 1);
    top->addWidget(m_groups);
    auto* folderRow = new QHBoxLayout;
    folderRow->addWidget(m_folderButton);
    folderRow->addWidget(m_folderLabel, 1);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(top);
    layout->addLayout(folderRow);
    layout->addWidget(m_list, 1);

    connect(m_search, &QLineEdit::textChanged, this, [this] { applyFilter(); });
    connect(m_groups, &QComboBox::currentIndexChanged, this, [this] { applyFilter(); });
    connect(m_folderButton, &QPushButton::clicked, this, &HdriBrowserPanel::chooseFolder);
    connect(m_list, &QListWidget::itemClicked, this,
            [this](QListWidgetItem* item) { choose(item->data(Qt::UserRole).toString()); });
    connect(m_loader, &HdriThumbnailLoader::loaded, this, &HdriBrowserPanel::showThumbnail);
    connect(m_loader, &HdriThumbnailLoader::idle, this, &HdriBrowserPanel::thumbnailsFinished);
    connect(m_document, &SceneDocument::changed, this, [this](SceneParts parts) {
        if (parts & ScenePart::Environment)
            highlightCurrent();
    });

    m_folder = m_settings.value(kFolderKey).toString();
    rebuild();
}

HdriBrowserPanel::~HdriBrowserPanel() = default; // the loader (a child) waits for its worker

void HdriBrowserPanel::setFolder(const QString& folder)
{
    m_folder = folder.isEmpty() ? QString() : absolute(folder);
    m_settings.setValue(kFolderKey, m_folder);
    // Thumbnails of the old folder not started yet are not wanted any more.
    for (const QString& path : m_loader->dropQueued())
        m_requested.remove(path);
    rebuild();
}

void HdriBrowserPanel::chooseFolder()
{
    const QString folder = QFileDialog::getExistingDirectory(this, tr("Folder of HDRIs"), m_folder);
    if (!folder.isEmpty())
        setFolder(folder);
}

void HdriBrowserPanel::refreshRecent()
{
    QStringList before;
    for (const Entry& e : m_entries)
        if (e.groups & Recent)
            before << e.path;
    QStringList now;
    for (const QString& path : RecentFiles(m_settings, "hdris").files())
        if (QFileInfo(path).isFile())
            now << absolute(path);
    if (now != before)
        rebuild();
}

void HdriBrowserPanel::rebuild()
{
    // Built-ins first, then the recent ones, then the folder's; a file in several groups is listed once.
    QList<Entry> entries;
    const auto add = [&entries](const QString& path, Group group) {
        const QString clean = absolute(path);
        for (Entry& e : entries)
            if (e.path == clean) {
                e.groups |= group;
                return;
            }
        entries.push_back({clean, int(group)});
    };
    for (const QString& path : builtInHdris())
        add(path, BuiltIn);
    for (const QString& path : RecentFiles(m_settings, "hdris").files())
        if (QFileInfo(path).isFile())
            add(path, Recent);
    for (const QString& path : hdrisIn(m_folder))
        add(path, Folder);
    m_entries = entries;
    m_groupsOf.clear();
    for (const Entry& e : m_entries)
        m_groupsOf.insert(e.path, e.groups);
    m_folderLabel->setText(m_folder.isEmpty() ? tr("No folder chosen") : QDir::toNativeSeparators(m_folder));
    m_folderLabel->setToolTip(m_folderLabel->text());

    const QSignalBlocker block(m_list);
    m_list->clear();
    m_highlighted.clear();
    for (const Entry& entry : m_entries) {
        const QImage shown = m_thumbnails.value(entry.path, m_pendingImage);
        auto* item = new QListWidgetItem(QIcon(QPixmap::fromImage(shown)), QFileInfo(entry.path).completeBaseName());
        item->setData(Qt::UserRole, entry.path);
        item->setToolTip(toolTipFor(entry));
        m_list->addItem(item);
        // A file changed since its thumbnail was made gets a new one (the disk cache's key changes too).
        const QDateTime stamp = QFileInfo(entry.path).lastModified();
        if (m_requested.contains(entry.path) && m_stamps.value(entry.path) != stamp) {
            m_requested.remove(entry.path);
            m_thumbnails.remove(entry.path);
            m_errors.remove(entry.path);
            item->setIcon(QIcon(QPixmap::fromImage(m_pendingImage)));
        }
        if (!m_requested.contains(entry.path)) {
            m_requested.insert(entry.path);
            m_stamps.insert(entry.path, stamp);
            m_loader->request(entry.path);
        }
    }
    applyFilter();
    highlightCurrent();
}

QString HdriBrowserPanel::toolTipFor(const Entry& entry) const
{
    QStringList groups;
    if (entry.groups & BuiltIn)
        groups << tr("built-in");
    if (entry.groups & Recent)
        groups << tr("recent");
    if (entry.groups & Folder)
        groups << tr("in the folder");
    QString tip = QStringLiteral("<b>%1</b><br>%2<br><i>%3</i>")
                      .arg(QFileInfo(entry.path).fileName().toHtmlEscaped(),
                           QDir::toNativeSeparators(entry.path).toHtmlEscaped(), groups.join(", "));
    if (const QString error = m_errors.value(entry.path); !error.isEmpty())
        tip += QStringLiteral("<br><span style=\"color:#d04040\">%1</span>").arg(error.toHtmlEscaped());
    return tip;
}

void HdriBrowserPanel::showThumbnail(const QString& path, const QImage& image, const QString& error)
{
    if (image.isNull()) {
        m_thumbnails.insert(path, m_brokenImage);
        m_errors.insert(path, error);
    } else {
        m_thumbnails.insert(path, image);
        m_errors.remove(path);
    }
    QListWidgetItem* item = itemFor(path);
    if (!item)
        return; // no longer listed (another folder was chosen while it was made)
    item->setIcon(QIcon(QPixmap::fromImage(m_thumbnails.value(path))));
    item->setToolTip(toolTipFor({path, m_groupsOf.value(path)}));
}

void HdriBrowserPanel::choose(const QString& path)
{
    if (!path.isEmpty())
        emit hdriChosen(path);
}

void HdriBrowserPanel::highlightCurrent()
{
    const std::string& hdri = m_document->scene().environment.hdriPath;
    const QString current = absolute(hdri.empty() ? defaultHdriPath() : QString::fromStdString(hdri));
    // A rotation or exposure drag changes the environment on every step: nothing to do unless the
    // HDRI itself changed (or the list was rebuilt, which resets m_highlighted).
    if (current == m_highlighted)
        return;
    m_highlighted = current;
    const QSignalBlocker block(m_list);
    QListWidgetItem* found = nullptr;
    for (int row = 0; row < m_list->count(); ++row) {
        QListWidgetItem* item = m_list->item(row);
        const bool isCurrent = item->data(Qt::UserRole).toString() == current;
        QFont font = item->font();
        font.setBold(isCurrent);
        item->setFont(font);
        if (isCurrent)
            found = item;
    }
    if (found) {
        m_list->setCurrentItem(found);
        m_list->scrollToItem(found);
    } else {
        m_list->clearSelection();
        m_list->setCurrentItem(nullptr);
    }
}

void HdriBrowserPanel::setFilter(const QString& text)
{
    m_search->setText(text); // applyFilter() follows through textChanged
    applyFilter();
}

void HdriBrowserPanel::setShownGroups(int groups)
{
    const int index = m_groups->findData(groups);
    if (index >= 0)
        m_groups->setCurrentIndex(index);
}

void HdriBrowserPanel::applyFilter()
{
    const QString needle = m_search->text().trimmed();
    const int groups = m_groups->currentData().toInt();
    for (int row = 0; row < m_list->count(); ++row) {
        QListWidgetItem* item = m_list->item(row);
        const QString path = item->data(Qt::UserRole).toString();
        item->setHidden(!(m_groupsOf.value(path) & groups) || !QFileInfo(path).fileName().contains(needle, Qt::CaseInsensitive));
    }
}

QListWidgetItem* HdriBrowserPanel::itemFor(const QString& path) const
{
    const QString clean = absolute(path);
    for (int row = 0; row < m_list->count(); ++row)
        if (m_list->item(row)->data(Qt::UserRole).toString() == clean)
            return m_list->item(row);
    return nullptr;
}

QStringList HdriBrowserPanel::listedPaths(int groups) const
{
    QStringList paths;
    for (const Entry& e : m_entries)
        if (e.groups & groups)
            paths << e.path;
    return paths;
}

QStringList HdriBrowserPanel::visiblePaths() const
{
    QStringList paths;
    for (int row = 0; row < m_list->count(); ++row)
        if (!m_list->item(row)->isHidden())
            paths << m_list->item(row)->data(Qt::UserRole).toString();
    return paths;
}

QImage HdriBrowserPanel::thumbnail(const QString& path) const
{
    return m_thumbnails.value(absolute(path));
}

bool HdriBrowserPanel::isBroken(const QString& path) const
{
    return m_errors.contains(absolute(path));
}

QString HdriBrowserPanel::currentPath() const
{
    const QListWidgetItem* item = m_list->currentItem();
    return item && item->isSelected() ? item->data(Qt::UserRole).toString() : QString();
}

bool HdriBrowserPanel::thumbnailsPending() const
{
    return m_loader->pending() > 0;
}

} // namespace lookbench::editor
