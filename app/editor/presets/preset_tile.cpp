#include "editor/presets/preset_tile.h"

#include <QCoreApplication>
#include <QFontMetrics>
#include <QPainter>
#include <QPixmap>

#include <algorithm>

namespace lookbench::editor {
namespace {
QString tr(const char* text)
{
    return QCoreApplication::translate("PresetTile", text);
}

constexpr int kTextMargin = 8; // the delegate's padding either side of the wrapped text, and a little more
} // namespace

QIcon presetTileIcon(const QImage& thumbnail, int size, bool user)
{
    QPixmap pixmap(size, size);
    if (thumbnail.isNull())
        pixmap.fill(QColor(118, 118, 118)); // the rig's 0.18 grey background as PBR Neutral shows it, roughly
    else
        pixmap = QPixmap::fromImage(thumbnail.scaled(size, size));
    if (user) {
        QPainter p(&pixmap);
        p.setRenderHint(QPainter::Antialiasing);
        QFont font = p.font();
        font.setPixelSize(std::max(8, size / 9));
        font.setBold(true);
        p.setFont(font);
        const QString label = tr("USER");
        const QRect text = QFontMetrics(font).boundingRect(label);
        const QRectF badge(2, 2, text.width() + 8, text.height() + 2);
        p.setPen(Qt::NoPen);
        p.setBrush(QColor(40, 110, 200));
        p.drawRoundedRect(badge, 3, 3);
        p.setPen(Qt::white);
        p.drawText(badge, Qt::AlignCenter, label);
    }
    return QIcon(pixmap);
}

QString presetTileToolTip(const PresetTileText& t)
{
    QString tip = QStringLiteral("<b>%1</b>").arg(t.name.toHtmlEscaped());
    if (!t.description.isEmpty())
        tip += QStringLiteral("<br>%1").arg(t.description.toHtmlEscaped());
    QStringList facts;
    if (!t.category.isEmpty())
        facts << tr("Category: %1").arg(t.category.toHtmlEscaped());
    if (!t.tags.isEmpty())
        facts << tr("Tags: %1").arg(t.tags.join(", ").toHtmlEscaped());
    if (!facts.isEmpty())
        tip += QStringLiteral("<br><i>%1</i>").arg(facts.join(QString::fromUtf8(" \u00b7 ")));
    tip += t.user ? tr("<br>Your preset: right-click to rename or delete it")
                  : tr("<br>Built-in (read-only): applying it opens a copy");
    return tip;
}

bool presetTileMatches(const PresetTileText& t, const QString& id, const QString& needle)
{
    if (needle.isEmpty())
        return true;
    auto has = [&](const QString& s) { return s.contains(needle, Qt::CaseInsensitive); };
    return has(t.name) || has(id) || has(t.category) || has(t.description) ||
           std::any_of(t.tags.begin(), t.tags.end(), has);
}

QSize presetGridSize(const QStringList& names, const QFont& font, int thumbnailSize)
{
    const QFontMetrics fm(font);
    int textWidth = thumbnailSize + 32;
    const int widest = std::max(textWidth, int(thumbnailSize * 2.5));
    for (const QString& name : names)
        for (const QString& word : name.split(' ', Qt::SkipEmptyParts))
            textWidth = std::max(textWidth, std::min(widest, fm.horizontalAdvance(word) + 4));
    int textHeight = fm.lineSpacing();
    for (const QString& name : names)
        textHeight = std::max(textHeight, fm.boundingRect(QRect(0, 0, textWidth, 100000),
                                                          Qt::TextWordWrap | Qt::AlignHCenter, name).height());
    return QSize(textWidth + 2 * kTextMargin, thumbnailSize + textHeight + 16);
}

int presetTextWidth(QSize grid)
{
    return grid.width() - 2 * kTextMargin;
}

} // namespace lookbench::editor
