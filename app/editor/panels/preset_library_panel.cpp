#include "editor/panels/preset_library_panel.h"

#include "display/display_image.h"
#include "gl/headless_context.h"
#include "material/material_json.h"
#include "preview/thumbnail_renderer.h"

#include <QCryptographicHash>
#include <QDir>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFile>
#include <QFileInfo>
#include <QLineEdit>
#include <QListWidget>
#include <QMimeData>
#include <QStandardPaths>
#include <QUrl>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>

#include <cstring>

namespace lookbench::editor {
namespace {

constexpr int kIndexRole = Qt::UserRole + 1;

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

QIcon pendingThumbnailIcon(int size)
{
    QPixmap pixmap(size, size);
    pixmap.fill(QColor(118, 118, 118)); // the rig's 0.18 grey background as PBR Neutral shows it, roughly
    return QIcon(pixmap);
}

QImage toImage(const ThumbnailImage& thumbnail)
{
    const std::vector<std::uint8_t> rgb = thumbnail.rgb8();
    QImage image(thumbnail.size, thumbnail.size, QImage::Format_RGB888);
    for (int y = 0; y < thumbnail.size; ++y)
        std::memcpy(image.scanLine(y), rgb.data() + size_t(y) * size_t(thumbnail.size) * 3, size_t(thumbnail.size) * 3);
    return image;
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
    // parameters, and a user's preset that changes a texture but not its JSON keeps a stale
    // thumbnail until the cache is cleared, which is cheaper than hashing megabytes on every start.
    QCryptographicHash hash(QCryptographicHash::Sha1);
    hash.addData(file.readAll());
    hash.addData(ThumbnailRig::kVersion);
    hash.addData(QByteArray::number(thumbnailSize));
    return QString::fromLatin1(hash.result().toHex()) + ".png";
}

PresetLibraryPanel::PresetLibraryPanel(QWidget* parent, std::vector<PresetEntry> presets, QString cacheFolder,
                                       int thumbnailSize)
    : QWidget(parent), m_size(thumbnailSize)
{
    setAcceptDrops(true);
    m_search = new QLineEdit(this);
    m_search->setObjectName("presetSearch");
    m_search->setPlaceholderText(tr("Search presets"));
    m_search->setClearButtonEnabled(true);
    m_list = new PresetList(this);
    m_list->setObjectName("presetList");
    m_list->setViewMode(QListView::IconMode);
    m_list->setIconSize(QSize(m_size, m_size));
    m_list->setGridSize(QSize(m_size + 16, m_size + 36));
    m_list->setResizeMode(QListView::Adjust);
    m_list->setMovement(QListView::Static);
    m_list->setWordWrap(true);
    m_list->setUniformItemSizes(true);
    m_list->setSelectionMode(QAbstractItemView::SingleSelection);
    m_list->setDragEnabled(true);
    m_list->setDragDropMode(QAbstractItemView::DragOnly);
    m_list->setDefaultDropAction(Qt::CopyAction);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(m_search);
    layout->addWidget(m_list, 1);

    connect(m_search, &QLineEdit::textChanged, this, &PresetLibraryPanel::setFilter);
    connect(m_list, &QListWidget::itemClicked, this,
            [this](QListWidgetItem* item) { applyPreset(item->data(Qt::UserRole).toString()); });

    const QIcon pending = pendingThumbnailIcon(m_size);
    std::vector<int> toRender;
    for (const PresetEntry& entry : presets) {
        Preset preset;
        preset.id = QString::fromStdString(entry.id);
        preset.jsonPath = QString::fromStdString(entry.jsonPath.string());
        std::string error;
        const auto document = loadMaterial(entry.jsonPath, &error);
        preset.name = document ? QString::fromStdString(document->material.name) : preset.id;
        const QString key = cacheFileName(preset.jsonPath, m_size);
        if (!key.isEmpty() && !cacheFolder.isEmpty())
            preset.cachePath = QDir(cacheFolder).filePath(key);

        const int index = int(m_presets.size());
        auto* item = new QListWidgetItem(pending, preset.name, m_list);
        item->setData(Qt::UserRole, preset.id);
        item->setData(kIndexRole, index);
        item->setToolTip(preset.jsonPath);
        if (!document) {
            item->setToolTip(QString::fromStdString(error));
            item->setFlags(item->flags() & ~(Qt::ItemIsEnabled | Qt::ItemIsDragEnabled));
            // Queued: whoever connects to message() right after construction still hears it.
            QMetaObject::invokeMethod(
                this, [this, error] { emit message(QString::fromStdString(error)); }, Qt::QueuedConnection);
        } else if (QImage cached(preset.cachePath); !preset.cachePath.isEmpty() && cached.size() == QSize(m_size, m_size)) {
            preset.thumbnail = cached;
            item->setIcon(QIcon(QPixmap::fromImage(cached)));
            ++m_fromCache;
        } else {
            toRender.push_back(index);
        }
        m_presets.push_back(std::move(preset));
    }
    startRendering(toRender);
}

PresetLibraryPanel::~PresetLibraryPanel()
{
    m_cancel->store(true);
    m_worker.waitForFinished(); // results it posted after this are dropped with the panel
}

void PresetLibraryPanel::startRendering(const std::vector<int>& indices)
{
    if (indices.empty())
        return;
    struct Job {
        int index;
        std::string jsonPath;
        QString cachePath;
    };
    std::vector<Job> jobs;
    for (int i : indices)
        jobs.push_back({i, m_presets[size_t(i)].jsonPath.toStdString(), m_presets[size_t(i)].cachePath});
    m_pending = int(jobs.size());
    const int size = m_size;
    auto cancel = m_cancel;
    // `this` outlives the worker (the destructor waits for it), so posting to it is safe.
    m_worker = QtConcurrent::run([this, jobs, size, cancel] {
        auto post = [this](int index, QImage image, QString error) {
            QMetaObject::invokeMethod(
                this, [this, index, image, error] { showThumbnail(index, image, error); }, Qt::QueuedConnection);
        };
        std::string error;
        std::unique_ptr<HeadlessContext> context = HeadlessContext::create(&error);
        std::unique_ptr<ThumbnailStudio> studio = context ? ThumbnailStudio::create(&error) : nullptr;
        for (const Job& job : jobs) {
            if (cancel->load())
                break;
            if (!studio) {
                post(job.index, {}, tr("Preset thumbnails unavailable: %1").arg(QString::fromStdString(error)));
                continue;
            }
            std::string renderError;
            const auto thumbnail = studio->renderFile(job.jsonPath, size, &renderError);
            if (!thumbnail) {
                post(job.index, {}, QString::fromStdString(renderError));
                continue;
            }
            // A cache that cannot be written only costs a re-render next time; the thumbnail is shown.
            if (!job.cachePath.isEmpty() && QDir().mkpath(QFileInfo(job.cachePath).absolutePath()))
                writePng8(job.cachePath.toStdString(), thumbnail->size, thumbnail->size, thumbnail->rgb.data());
            post(job.index, toImage(*thumbnail), {});
        }
        studio.reset(); // its GL objects go while the worker's context is current
    });
}

void PresetLibraryPanel::showThumbnail(int index, const QImage& image, const QString& error)
{
    Preset& preset = m_presets[size_t(index)];
    QListWidgetItem* item = itemFor(preset.id);
    if (image.isNull()) {
        if (item)
            item->setToolTip(error);
        if (error != m_lastError) // no context or no HDRI fails every preset alike: say it once
            emit message(error);
        m_lastError = error;
    } else {
        preset.thumbnail = image;
        ++m_rendered;
        if (item)
            item->setIcon(QIcon(QPixmap::fromImage(image)));
    }
    if (--m_pending == 0)
        emit thumbnailsFinished();
}

void PresetLibraryPanel::setFilter(const QString& text)
{
    if (m_search->text() != text)
        m_search->setText(text); // comes back here through textChanged
    const QString needle = text.trimmed();
    for (int row = 0; row < m_list->count(); ++row) {
        QListWidgetItem* item = m_list->item(row);
        const Preset& preset = m_presets[size_t(item->data(kIndexRole).toInt())];
        const bool match = needle.isEmpty() || preset.name.contains(needle, Qt::CaseInsensitive) ||
                           preset.id.contains(needle, Qt::CaseInsensitive);
        item->setHidden(!match);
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

QImage PresetLibraryPanel::thumbnail(const QString& id) const
{
    const Preset* p = find(id);
    return p ? p->thumbnail : QImage();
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
