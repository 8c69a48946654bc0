#pragma once
// Checks that an image file can be used as a material texture before the document takes it, and
// makes its thumbnail. A refused file never reaches the material, so the slot keeps its old map.

#include <QImage>
#include <QString>

namespace lookbench::editor {

struct TextureProbe {
    bool ok = false;
    QString error;       // "<file>: <reason>" when !ok
    int width = 0;
    int height = 0;
    int channels = 0;
    QImage thumbnail;    // at most `thumbnailSize` on its longer side, display-encoded for the UI
};

// Opens `path` with OpenImageIO (every format the renderer reads) and reads a thumbnail.
// Refuses missing and unreadable files, zero-sized images and images larger than 16384 on a side.
TextureProbe probeTexture(const QString& path, int thumbnailSize = 64);

} // namespace lookbench::editor
