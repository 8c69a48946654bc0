#pragma once
// One HDRI's thumbnail for the HDRI browser: a small lat-long preview, width x width / 2, read through
// OpenImageIO at reduced size (loadHdri's box reduction while it reads, so a 16K file never sits in
// memory whole), auto-exposed to its log-average luminance and shown through PBR Neutral in sRGB.
// The look's own display settings are not used: a thumbnail compares HDRIs, and one tonemapping keeps
// the disk cache valid whatever the look. Plain functions, safe on any thread.

#include <QImage>
#include <QString>

namespace lookbench::editor {

// Bump when the thumbnail's making changes, so cached ones are made again.
constexpr int kHdriThumbnailVersion = 1;

struct HdriThumbnail {
    QImage image;   // RGB888, width x width / 2; null when the file could not be read
    QString error;  // "<file>: <reason>" when image is null
    bool fromCache = false;
};

// "<sha1 of the version, the absolute path, the file's mtime and size, and the width>.png": a file
// changed or replaced in place gets a new name. Empty when the file cannot be examined.
QString hdriThumbnailCacheName(const QString& path, int width);

// Makes the thumbnail from the file (no cache).
HdriThumbnail makeHdriThumbnail(const QString& path, int width);

// The cached thumbnail under `cacheFolder` when there is one of the right size, else makes it and
// writes it there atomically (a cache that cannot be written only costs a remake next time).
HdriThumbnail loadOrMakeHdriThumbnail(const QString& path, const QString& cacheFolder, int width);

// What a tile shows while its thumbnail is made, and for a file that could not be read.
QImage hdriPendingImage(int width);
QImage hdriBrokenImage(int width);

// The exposure (EV) that maps the log-average luminance of the positive pixels to middle grey
// (0.18), clamped to [-16, 16]; 0 for an image with no positive pixel.
float autoExposureEV(const float* rgb, long long pixelCount);

} // namespace lookbench::editor
