#include "editor/panels/preset_library_panel.h"

#include "display/display_image.h"
#include "editor/error_out.h"
#include "gl/headless_context.h"
#include "material/material_json.h"
#include "preview/thumbnail_renderer.h"

#include <QCryptographicHash>
#include <QDir>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFile>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QInputDialog>
#include <QLineEdit>
#include <QListWidget>
#include <QMenu>
#include <QMessageBox>
#include <QMimeData>
#include <QStandardPaths>
#include <QToolButton>
#include <QUrl>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>

#include <cstring>
#include <utility>

namespace lookbench::editor {
namespace {

// The list hands drags to the panel so what a drag carries is defined (and tested) in one place.
class PresetList : public QListWidget {
public:
    explicit PresetList(const PresetLibraryPanel* panel) : m_panel(panel) {}

protected:
    QStringList mimeTypes() const override { return {"text/uri-list", "text/plain"}; }
    // Copy only: a drop accepted as a move would make the view delete the dragged item.
    void startDrag(Qt::DropActions) override { QListWidget::startDrag(Qt::CopyAction); }
    QMimeData* mimeData(const QList<QListWidgetItem*>& items) const override
    {
        return items.isEmpty() ? nullptr : m_panel->createDragData(items.front()->data(Qt::UserRole).toString());
    }

private:
    const PresetLibraryPanel* m_panel;
};

// The dropped files a material can be imported from.
QStringList importableFiles(const QMimeData* mime)
{
    QStringList files;
    if (mime)
        for (const QUrl& url : mime->urls()) {
            const QString suffix = QFileInfo(url.toLocalFile()).suffix().toLower();
            if (url.isLocalFile() && (suffix == "gltf" || suffix == "glb" || suffix == "zip"))
                files << url.toLocalFile();
        }
    return files;
}

QImage toImage(const ThumbnailImage& thumbnail)
{
    const std::vector<std::uint8_t> rgb = thumbnail.rgb8();
    QImage image(thumbnail.size, thumbnail.size, QImage::Format_RGB888);
    for (int y = 0; y < thumbnail.size; ++y)
        std::memcpy(image.scanLine(y), rgb.data() + size_t(y) * size_t(thumbnail.size) * 3, size_t(thumbnail.size) * 3);
    return image;
}

// A user preset's own thumbnail, when it is at least as new as its material and of the right size.
QImage freshUserThumbnail(const QString& jsonPath, const QString& thumbnailPath, int size)
{
    const QFileInfo thumb(thumbnailPath), json(jsonPath);
    if (!thumb.isFile() || thumb.lastModified() < json.lastModified())
        return {};
    const QImage image(thumbnailPath);
    return image.size() == QSize(size, size) ? image : QImage();
}

QString userId(const std::string& folder)
{
    return QStringLiteral("user/") + QString::fromStdString(folder);
}

} // namespace

std::vector<PresetEntry> PresetLibraryPanel::builtIn()
{
    std::string error;
    return builtInPresets(&error); // empty when the library is not installed: the dock is then empty
}

QString PresetLibraryPanel::defaultCacheFolder()
{
    return QStandardPaths::writableLocation(QStandardPaths::CacheLocation) + "/thumbnails";
}

QString PresetLibraryPanel::cacheFileName(const QString& jsonPath, int thumbnailSize)
{
    QFile file(jsonPath);
    if (!file.open(QIODevice::ReadOnly))
        return {};
    // The preset's textures are not hashed: the built-in ones are generated from the JSON's own
    // parameters, and hashing megabytes of maps on every start would cost more than it saves.
    QCryptographicHash hash(QCryptographicHash::Sha1);
    hash.addData(file.readAll());
    hash.addData(ThumbnailRig::kVersion);
    hash.addData(QByteArray::number(thumbnailSize));
    return QString::fromLatin1(hash.result().toHex()) + ".png";
}

PresetLibraryPanel::PresetLibraryPanel(QWidget* parent, std::vector<PresetEntry> presets, QString cacheFolder,
                                       int thumbnailSize, QString userFolder)
    : QWidget(parent), m_size(thumbnailSize)
{
    setAcceptDrops(true);
    m_search = new QLineEdit(this);
    m_search->setObjectName("presetSearch");
    m_search->setPlaceholderText(tr("Search name, category, description, tags"));
    m_search->setClearButtonEnabled(true);
    m_saveButton = new QToolButton(this);
    m_saveButton->setObjectName("saveAsPreset");
    m_saveButton->setText(tr("Save as preset..."));
    m_saveButton->setToolTip(tr("Save the current material, its textures and a thumbnail into your preset library"));
    m_list = new PresetList(this);
    m_list->setObjectName("presetList");
    m_list->setViewMode(QListView::IconMode);
    m_list->setIconSize(QSize(m_size, m_size));
    m_list->setResizeMode(QListView::Adjust);
    m_list->setMovement(QListView::Static);
    m_list->setWordWrap(true);
    m_list->setTextElideMode(Qt::ElideMiddle); // only a word wider than 2.5 thumbnails; the tooltip has it whole
    // Not uniform: a uniform view sizes every cell like the first item, so "Brushed aluminium" under a
    // one-line "Bricks" was cut to "Brushed..." (issue 18). Each item is as tall as its name needs.
    m_list->setUniformItemSizes(false);
    m_list->setSelectionMode(QAbstractItemView::SingleSelection);
    m_list->setDragEnabled(true);
    m_list->setDragDropMode(QAbstractItemView::DragOnly);
    m_list->setDefaultDropAction(Qt::CopyAction);
    m_list->setContextMenuPolicy(Qt::CustomContextMenu);
    auto* top = new QHBoxLayout;
    top->addWidget(m_search, 1);
    top->addWidget(m_saveButton);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(top);
    layout->addWidget(m_list, 1);

    connect(m_search, &QLineEdit::textChanged, this, &PresetLibraryPanel::setFilter);
    connect(m_list, &QListWidget::itemClicked, this,
            [this](QListWidgetItem* item) { applyPreset(item->data(Qt::UserRole).toString()); });
    connect(m_list, &QWidget::customContextMenuRequested, this, &PresetLibraryPanel::showContextMenu);
    connect(m_saveButton, &QToolButton::clicked, this, &PresetLibraryPanel::saveAsPresetRequested);

    for (const PresetEntry& entry : presets)
        addPreset(entry, cacheFolder, -1);
    if (!userFolder.isEmpty()) {
        m_user.emplace(userFolder);
        reloadUserPresets(); // also renders what is missing
    } else {
        refreshGrid();
        startWorker();
    }
}

PresetLibraryPanel::~PresetLibraryPanel()
{
    m_cancel->store(true);
    m_worker.waitForFinished(); // results it posted after this are dropped with the panel
}

void PresetLibraryPanel::addPreset(const PresetEntry& entry, const QString& cacheFolder, int row)
{
    Preset preset;
    preset.id = entry.user ? userId(entry.id) : QString::fromStdString(entry.id);
    preset.jsonPath = QString::fromStdString(entry.jsonPath.string());
    preset.text.user = entry.user;
    std::string error;
    const auto document = loadMaterial(entry.jsonPath, &error);
    preset.text.name = document ? QString::fromStdString(document->material.name) : QString::fromStdString(entry.id);
    if (document) {
        const PresetMetadata metadata = presetMetadata(*document);
        preset.text.description = QString::fromStdString(metadata.description);
        preset.text.category = QString::fromStdString(metadata.category);
        for (const std::string& tag : metadata.tags)
            preset.text.tags << QString::fromStdString(tag);
    }
    if (entry.user) {
        preset.cachePath = UserPresetLibrary::thumbnailPath(preset.jsonPath);
    } else if (const QString key = cacheFileName(preset.jsonPath, m_size); !key.isEmpty() && !cacheFolder.isEmpty()) {
        preset.cachePath = QDir(cacheFolder).filePath(key);
    }

    auto* item = new QListWidgetItem(presetTileIcon({}, m_size, entry.user), preset.text.name);
    m_list->insertItem(row < 0 ? m_list->count() : row, item);
    item->setData(Qt::UserRole, preset.id);
    item->setToolTip(presetTileToolTip(preset.text));
    if (!document) {
        item->setToolTip(QString::fromStdString(error));
        item->setFlags(item->flags() & ~(Qt::ItemIsEnabled | Qt::ItemIsDragEnabled));
        // Queued: whoever connects to message() right after construction still hears it.
        QMetaObject::invokeMethod(
            this, [this, error] { emit message(QString::fromStdString(error)); }, Qt::QueuedConnection);
    } else {
        QImage cached = entry.user ? freshUserThumbnail(preset.jsonPath, preset.cachePath, m_size)
                                   : QImage(preset.cachePath);
        if (!preset.cachePath.isEmpty() && cached.size() == QSize(m_size, m_size)) {
            preset.thumbnail = cached;
            item->setIcon(presetTileIcon(cached, m_size, entry.user));
            ++m_fromCache;
        } else {
            queueRender(preset);
        }
    }
    m_presets.push_back(std::move(preset));
}

void PresetLibraryPanel::queueRender(const Preset& preset)
{
    m_queue.push_back({preset.id, preset.jsonPath.toStdString(), preset.cachePath, !preset.text.user});
    ++m_pending;
}

void PresetLibraryPanel::startWorker()
{
    if (m_queue.empty() || m_worker.isRunning())
        return;
    std::vector<Job> jobs;
    jobs.swap(m_queue);
    const int size = m_size;
    auto cancel = m_cancel;
    // `this` outlives the worker (the destructor waits for it), so posting to it is safe.
    m_worker = QtConcurrent::run([this, jobs, size, cancel] {
        auto post = [this](QString id, QImage image, QString error) {
            QMetaObject::invokeMethod(
                this, [this, id, image, error] { showThumbnail(id, image, error); }, Qt::QueuedConnection);
        };
        std::string error;
        std::unique_ptr<HeadlessContext> context = HeadlessContext::create(&error);
        std::unique_ptr<ThumbnailStudio> studio = context ? ThumbnailStudio::create(&error) : nullptr;
        for (const Job& job : jobs) {
            if (cancel->load())
                break;
            if (!studio) {
                post(job.id, {}, tr("Preset thumbnails unavailable: %1").arg(QString::fromStdString(error)));
                continue;
            }
            std::string renderError;
            const auto thumbnail = studio->renderFile(job.jsonPath, size, &renderError);
            if (!thumbnail) {
                post(job.id, {}, QString::fromStdString(renderError));
                continue;
            }
            // A cache that cannot be written only costs a re-render next time; the thumbnail is shown.
            // A user preset deleted meanwhile has no folder, and none is made for it.
            const QString folder = QFileInfo(job.cachePath).absolutePath();
            if (!job.cachePath.isEmpty() && (job.createFolder ? QDir().mkpath(folder) : QFileInfo(folder).isDir()))
                writePng8(job.cachePath.toStdString(), thumbnail->size, thumbnail->size, thumbnail->rgb.data());
            post(job.id, toImage(*thumbnail), {});
        }
        studio.reset(); // its GL objects go while the worker's context is current
        // Jobs queued meanwhile: started once this run has ended (it is about to).
        QMetaObject::invokeMethod(
            this,
            [this] {
                m_worker.waitForFinished();
                startWorker();
            },
            Qt::QueuedConnection);
    });
}

void PresetLibraryPanel::showThumbnail(const QString& id, const QImage& image, const QString& error)
{
    Preset* preset = find(id); // null: deleted or renamed while it rendered
    QListWidgetItem* item = itemFor(id);
    if (image.isNull()) {
        if (item)
            item->setToolTip(error);
        if (error != m_lastError) // no context or no HDRI fails every preset alike: say it once
            emit message(error);
        m_lastError = error;
    } else if (preset) {
        preset->thumbnail = image;
        ++m_rendered;
        if (item)
            item->setIcon(presetTileIcon(image, m_size, preset->text.user));
    }
    if (--m_pending == 0)
        emit thumbnailsFinished();
}

void PresetLibraryPanel::reloadUserPresets()
{
    if (!m_user)
        return;
    for (int row = m_list->count() - 1; row >= 0; --row)
        if (isUserPreset(m_list->item(row)->data(Qt::UserRole).toString()))
            delete m_list->takeItem(row);
    std::erase_if(m_presets, [](const Preset& p) { return p.text.user; });
    m_pending -= int(std::erase_if(m_queue, [](const Job& j) { return !j.createFolder; })); // queued again below
    int row = 0;
    for (const PresetEntry& entry : m_user->presets())
        addPreset(entry, {}, row++); // the user's own first
    refreshGrid();
    setFilter(m_search->text());
    startWorker();
}

void PresetLibraryPanel::refreshGrid()
{
    QStringList names;
    for (const Preset& p : m_presets)
        names << p.text.name;
    m_list->setGridSize(presetGridSize(names, m_list->font(), m_size));
}

bool PresetLibraryPanel::isUserPreset(const QString& id) const
{
    const Preset* p = find(id);
    return p && p->text.user;
}

QString PresetLibraryPanel::userPresetId(const QString& jsonPath) const
{
    const QString clean = QFileInfo(jsonPath).absoluteFilePath();
    for (const Preset& p : m_presets)
        if (p.text.user && QFileInfo(p.jsonPath).absoluteFilePath() == clean)
            return p.id;
    return {};
}

bool PresetLibraryPanel::renameUserPreset(const QString& id, const QString& newName, QString* error)
{
    const Preset* p = find(id);
    if (!p || !p->text.user || !m_user)
        return failWith(error, tr("%1: not one of your presets (built-in presets are read-only)").arg(id));
    const QString oldPath = p->jsonPath;
    if (m_beforeChange && !m_beforeChange(oldPath))
        return failWith(error, QString());
    QString why;
    const QString newPath = m_user->rename(oldPath, newName, &why);
    if (newPath.isEmpty()) {
        emit message(why);
        return failWith(error, why);
    }
    reloadUserPresets();
    emit userPresetRenamed(oldPath, newPath);
    return true;
}

bool PresetLibraryPanel::deleteUserPreset(const QString& id, QString* error)
{
    const Preset* p = find(id);
    if (!p || !p->text.user || !m_user)
        return failWith(error, tr("%1: not one of your presets (built-in presets are read-only)").arg(id));
    const QString path = p->jsonPath;
    const QString question =
        tr("Delete your preset \"%1\" with its textures and thumbnail? This cannot be undone.").arg(p->text.name);
    const bool yes = m_confirm ? m_confirm(question)
                               : QMessageBox::question(this, tr("Delete preset"), question,
                                                       QMessageBox::Yes | QMessageBox::Cancel,
                                                       QMessageBox::Cancel) == QMessageBox::Yes;
    if (!yes || (m_beforeChange && !m_beforeChange(path)))
        return failWith(error, QString());
    emit userPresetAboutToBeDeleted(path);
    QString why;
    if (!m_user->remove(path, &why)) {
        emit message(why);
        return failWith(error, why);
    }
    reloadUserPresets();
    emit userPresetDeleted(path);
    return true;
}

void PresetLibraryPanel::showContextMenu(const QPoint& at)
{
    QListWidgetItem* item = m_list->itemAt(at);
    const QString id = item ? item->data(Qt::UserRole).toString() : QString();
    QMenu menu(this);
    if (item && (item->flags() & Qt::ItemIsEnabled))
        menu.addAction(tr("Apply"), this, [this, id] { applyPreset(id); });
    if (isUserPreset(id)) {
        menu.addAction(tr("Rename..."), this, [this, id] {
            bool ok = false;
            const QString name = QInputDialog::getText(this, tr("Rename preset"), tr("New name:"), QLineEdit::Normal,
                                                       find(id) ? find(id)->text.name : QString(), &ok);
            if (ok)
                renameUserPreset(id, name);
        });
        menu.addAction(tr("Delete..."), this, [this, id] { deleteUserPreset(id); });
    }
    menu.addSeparator();
    menu.addAction(tr("Save current material as preset..."), this, &PresetLibraryPanel::saveAsPresetRequested);
    menu.exec(m_list->viewport()->mapToGlobal(at));
}

void PresetLibraryPanel::setFilter(const QString& text)
{
    if (m_search->text() != text)
        m_search->setText(text); // comes back here through textChanged
    const QString needle = text.trimmed();
    for (int row = 0; row < m_list->count(); ++row) {
        QListWidgetItem* item = m_list->item(row);
        const Preset* preset = find(item->data(Qt::UserRole).toString());
        item->setHidden(!preset || !presetTileMatches(preset->text, preset->id, needle));
    }
}

QStringList PresetLibraryPanel::visiblePresetIds() const
{
    QStringList ids;
    for (int row = 0; row < m_list->count(); ++row)
        if (!m_list->item(row)->isHidden())
            ids << m_list->item(row)->data(Qt::UserRole).toString();
    return ids;
}

QListWidgetItem* PresetLibraryPanel::itemFor(const QString& id) const
{
    for (int row = 0; row < m_list->count(); ++row)
        if (m_list->item(row)->data(Qt::UserRole).toString() == id)
            return m_list->item(row);
    return nullptr;
}

const PresetLibraryPanel::Preset* PresetLibraryPanel::find(const QString& id) const
{
    for (const Preset& p : m_presets)
        if (p.id == id)
            return &p;
    return nullptr;
}

PresetLibraryPanel::Preset* PresetLibraryPanel::find(const QString& id)
{
    return const_cast<Preset*>(std::as_const(*this).find(id));
}

QImage PresetLibraryPanel::thumbnail(const QString& id) const
{
    const Preset* p = find(id);
    return p ? p->thumbnail : QImage();
}

QString PresetLibraryPanel::jsonPathOf(const QString& id) const
{
    const Preset* p = find(id);
    return p ? p->jsonPath : QString();
}

void PresetLibraryPanel::applyPreset(const QString& id)
{
    if (const Preset* p = find(id))
        emit presetApplied(p->jsonPath);
}

QMimeData* PresetLibraryPanel::createDragData(const QString& id) const
{
    const Preset* p = find(id);
    if (!p)
        return nullptr;
    auto* mime = new QMimeData;
    mime->setUrls({QUrl::fromLocalFile(p->jsonPath)});
    mime->setText(p->id);
    return mime;
}

void PresetLibraryPanel::dragEnterEvent(QDragEnterEvent* event)
{
    if (!importableFiles(event->mimeData()).isEmpty())
        event->acceptProposedAction();
}

void PresetLibraryPanel::dropEvent(QDropEvent* event)
{
    const QStringList files = importableFiles(event->mimeData());
    if (files.isEmpty())
        return;
    event->acceptProposedAction();
    for (const QString& file : files)
        emit importRequested(file);
}

} // namespace lookbench::editor
