#pragma once
// How one preset looks in the Presets dock: its icon (the thumbnail, a "USER" badge on the user's
// own), its tooltip (name, description, category and tags: never a file path) and the grid cell
// size that shows every name whole, word-wrapped under the thumbnail (issue 18: no "Brushed...").

#include <QFont>
#include <QIcon>
#include <QImage>
#include <QSize>
#include <QString>
#include <QStringList>

namespace lookbench::editor {

struct PresetTileText {
    QString name, description, category;
    QStringList tags;
    bool user = false;
};

// `thumbnail` null: the pending grey square. User presets get a badge in the top-left corner.
QIcon presetTileIcon(const QImage& thumbnail, int size, bool user);
QString presetTileToolTip(const PresetTileText& text);
// Whether the preset matches the search `needle` (case-insensitive substring of name, category,
// description, a tag or `id`); an empty needle matches everything.
bool presetTileMatches(const PresetTileText& text, const QString& id, const QString& needle);

// The grid cell for thumbnails of `thumbnailSize` and these names in `font`: wide enough for the
// longest single word (up to 2.5 thumbnails), tall enough for the longest name wrapped in that width.
QSize presetGridSize(const QStringList& names, const QFont& font, int thumbnailSize);
// The width the delegate wraps names in, for a grid cell of `grid`.
int presetTextWidth(QSize grid);

} // namespace lookbench::editor
