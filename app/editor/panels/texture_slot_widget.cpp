#include "editor/panels/texture_slot_widget.h"

#include "editor/material/texture_probe.h"
#include "material/texture_channels.h"

#include <QComboBox>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QGridLayout>
#include <QLabel>
#include <QMimeData>
#include <QPushButton>
#include <QSignalBlocker>

namespace lookbench::editor {
namespace {
constexpr int kThumb = 48;

QString localFileOf(const QMimeData* mime)
{
    if (!mime || !mime->hasUrls() || mime->urls().size() != 1 || !mime->urls().first().isLocalFile())
        return {};
    return mime->urls().first().toLocalFile();
}
} // namespace

QString TextureSlotWidget::slotLabel(TextureSlot slot)
{
    switch (slot) {
    case TextureSlot::BaseColor: return tr("Base colour");
    case TextureSlot::Orm: return tr("ORM");
    case TextureSlot::Normal: return tr("Normal");
    case TextureSlot::Height: return tr("Height");
    case TextureSlot::Emissive: return tr("Emissive");
    case TextureSlot::ClearcoatNormal: return tr("Coat normal");
    case TextureSlot::Thickness: return tr("Thickness");
    case TextureSlot::Clearcoat: return tr("Coat");
    case TextureSlot::ClearcoatRoughness: return tr("Coat roughness");
    case TextureSlot::SheenColor: return tr("Sheen colour");
    case TextureSlot::SheenRoughness: return tr("Sheen roughness");
    case TextureSlot::Specular: return tr("Specular");
    case TextureSlot::SpecularColor: return tr("Specular colour");
    case TextureSlot::Roughness: return tr("Roughness");
    case TextureSlot::Metallic: return tr("Metallic");
    case TextureSlot::Occlusion: return tr("Occlusion");
    case TextureSlot::Anisotropy: return tr("Anisotropy direction");
    case TextureSlot::Iridescence: return tr("Iridescence");
    case TextureSlot::IridescenceThickness: return tr("Iridescence thickness");
    case TextureSlot::Count: break;
    }
    return {};
}

TextureSlotWidget::TextureSlotWidget(TextureSlot slot, QWidget* parent)
    : QWidget(parent), m_slot(slot), m_thumbnail(new QLabel(this)), m_name(new QLabel(this)),
      m_error(new QLabel(this)), m_clear(new QPushButton(tr("Clear"), this)), m_colorSpace(new QComboBox(this))
{
    setAcceptDrops(true);
    setObjectName(QStringLiteral("textureSlot_%1").arg(int(slot)));
    m_thumbnail->setFixedSize(kThumb, kThumb);
    m_thumbnail->setFrameShape(QFrame::StyledPanel);
    m_thumbnail->setAlignment(Qt::AlignCenter);
    m_error->setStyleSheet("color: #d04040;");
    m_error->setWordWrap(true);
    m_error->hide();
    auto* load = new QPushButton(tr("Load..."), this);
    m_colorSpace->addItem(tr("sRGB"), int(TextureColorSpace::Srgb));
    m_colorSpace->addItem(tr("Linear"), int(TextureColorSpace::Linear));
    m_colorSpace->addItem(tr("Raw (data)"), int(TextureColorSpace::Raw));
    m_colorSpace->setToolTip(tr("How the pixels are decoded; ORM, normal and height maps are data (Raw)"));

    auto* layout = new QGridLayout(this);
    layout->setContentsMargins(0, 2, 0, 2);
    layout->addWidget(m_thumbnail, 0, 0, 3, 1);
    layout->addWidget(new QLabel("<b>" + slotLabel(slot) + "</b>", this), 0, 1, 1, 3);
    layout->addWidget(m_name, 1, 1, 1, 3);
    layout->addWidget(load, 2, 1);
    layout->addWidget(m_clear, 2, 2);
    layout->addWidget(m_colorSpace, 2, 3);
    layout->addWidget(m_error, 3, 0, 1, 4);
    if (isOrmChannelSlot(slot)) {
        // A separate map reads one channel of its file, packed into the ORM layout on load.
        m_channel = new QComboBox(this);
        m_channel->setObjectName(QStringLiteral("channel"));
        for (const char* name : {"R", "G", "B", "A"})
            m_channel->addItem(tr("Channel %1").arg(QLatin1String(name)));
        m_channel->setToolTip(tr("The channel of the file this map reads; it replaces the ORM map's own"));
        layout->addWidget(m_channel, 4, 1, 1, 3);
        connect(m_channel, &QComboBox::activated, this,
                [this](int index) { emit channelChosen(m_slot, TextureChannel(index)); });
    }
    layout->setColumnStretch(3, 1);

    connect(load, &QPushButton::clicked, this, [this] {
        const QString path = QFileDialog::getOpenFileName(
            this, tr("Load %1 map").arg(slotLabel(m_slot)), {},
            tr("Images (*.png *.jpg *.jpeg *.tga *.tif *.tiff *.exr *.hdr *.bmp);;All files (*)"));
        if (!path.isEmpty())
            tryLoad(path);
    });
    connect(m_clear, &QPushButton::clicked, this, [this] { emit textureCleared(m_slot); });
    connect(m_colorSpace, &QComboBox::activated, this, [this](int index) {
        emit colorSpaceChosen(m_slot, TextureColorSpace(m_colorSpace->itemData(index).toInt()));
    });
    showTexture(TextureRef{});
}

void TextureSlotWidget::showTexture(const TextureRef& ref)
{
    const QString path = QString::fromStdString(ref.path);
    {
        const QSignalBlocker block(m_colorSpace);
        const int index = m_colorSpace->findData(int(ref.colorSpace));
        m_colorSpace->setCurrentIndex(index >= 0 ? index : 0);
    }
    if (m_channel) {
        const QSignalBlocker block(m_channel);
        m_channel->setCurrentIndex(int(ref.channel));
    }
    m_clear->setEnabled(!path.isEmpty());
    if (path == m_shownPath && (path.isEmpty() || hasThumbnail()))
        return;
    m_shownPath = path;
    m_thumbnail->clear();
    if (path.isEmpty()) {
        m_name->setText(tr("(none)"));
        m_name->setToolTip({});
        m_thumbnail->setText(tr("-"));
        return;
    }
    m_name->setText(QFileInfo(path).fileName());
    m_name->setToolTip(path);
    const TextureProbe probe = probeTexture(path, kThumb);
    if (probe.ok) {
        m_thumbnail->setPixmap(QPixmap::fromImage(probe.thumbnail));
    } else {
        // A material may name a texture that has since gone missing: say so, keep the path.
        m_thumbnail->setText(tr("?"));
        m_name->setText(QFileInfo(path).fileName() + tr(" (missing)"));
    }
}

bool TextureSlotWidget::tryLoad(const QString& path)
{
    const TextureProbe probe = probeTexture(path, kThumb);
    if (!probe.ok) {
        m_error->setText(tr("Refused: %1").arg(probe.error));
        m_error->show();
        emit refused(probe.error);
        return false;
    }
    m_error->hide();
    m_error->clear();
    emit textureChosen(m_slot, QFileInfo(path).absoluteFilePath());
    return true;
}

QString TextureSlotWidget::errorText() const
{
    return m_error->isVisible() || !m_error->text().isEmpty() ? m_error->text() : QString();
}

bool TextureSlotWidget::hasThumbnail() const
{
    return !m_thumbnail->pixmap().isNull();
}

void TextureSlotWidget::dragEnterEvent(QDragEnterEvent* event)
{
    if (!localFileOf(event->mimeData()).isEmpty())
        event->acceptProposedAction();
}

void TextureSlotWidget::dropEvent(QDropEvent* event)
{
    const QString path = localFileOf(event->mimeData());
    if (path.isEmpty())
        return;
    event->acceptProposedAction();
    tryLoad(path);
}

} // namespace lookbench::editor
