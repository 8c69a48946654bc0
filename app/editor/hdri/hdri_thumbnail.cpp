#include "editor/hdri/hdri_thumbnail.h"

#include "core/atomic_file.h"
#include "core/display_settings.h"
#include "image/hdr_image.h"
#include "math/tonemap.h"

#include <QCryptographicHash>
#include <QDateTime>
#include <QDir>
#include <QFileInfo>
#include <QPainter>

#include <algorithm>
#include <cmath>
#include <functional>

namespace lookbench::editor {
namespace {

// Area average of `image` into width x height: every output pixel averages the source pixels whose
// centres fall in its footprint (at least the nearest one, for sources smaller than the output).
std::vector<glm::vec3> areaResample(const HdrImage& image, int width, int height)
{
    std::vector<glm::vec3> out(size_t(width) * size_t(height));
    for (int y = 0; y < height; ++y) {
        const int y0 = int((long long)y * image.height / height);
        const int y1 = std::max(y0 + 1, int((long long)(y + 1) * image.height / height));
        for (int x = 0; x < width; ++x) {
            const int x0 = int((long long)x * image.width / width);
            const int x1 = std::max(x0 + 1, int((long long)(x + 1) * image.width / width));
            glm::vec3 sum(0.0f);
            for (int sy = y0; sy < y1; ++sy)
                for (int sx = x0; sx < x1; ++sx)
                    sum += image.at(sx, sy);
            out[size_t(y) * size_t(width) + size_t(x)] = sum / float((y1 - y0) * (x1 - x0));
        }
    }
    return out;
}

QImage tile(int width, const QColor& fill, const std::function<void(QPainter&, QRect)>& mark)
{
    QImage image(width, std::max(1, width / 2), QImage::Format_RGB888);
    image.fill(fill);
    QPainter painter(&image);
    painter.setRenderHint(QPainter::Antialiasing);
    mark(painter, image.rect());
    return image;
}

} // namespace

float autoExposureEV(const float* rgb, long long pixelCount)
{
    double logSum = 0.0;
    long long counted = 0;
    for (long long i = 0; i < pixelCount; ++i) {
        const float y = tonemap::luminance({rgb[3 * i], rgb[3 * i + 1], rgb[3 * i + 2]});
        if (y > 1e-8f && std::isfinite(y)) {
            logSum += std::log2(double(y));
            ++counted;
        }
    }
    if (counted == 0)
        return 0.0f;
    const double ev = std::log2(0.18) - logSum / double(counted);
    return float(std::clamp(ev, -16.0, 16.0));
}

QString hdriThumbnailCacheName(const QString& path, int width)
{
    const QFileInfo info(path);
    if (!info.isFile())
        return {};
    QCryptographicHash hash(QCryptographicHash::Sha1);
    hash.addData(QByteArray::number(kHdriThumbnailVersion));
    hash.addData(info.absoluteFilePath().toUtf8());
    hash.addData(QByteArray::number(info.lastModified().toMSecsSinceEpoch()));
    hash.addData(QByteArray::number(info.size()));
    hash.addData(QByteArray::number(width));
    return QString::fromLatin1(hash.result().toHex()) + ".png";
}

HdriThumbnail makeHdriThumbnail(const QString& path, int width)
{
    HdriThumbnail result;
    const int height = std::max(1, width / 2);
    HdrLoadOptions options;
    options.maxWidth = 2 * width; // reduced while reading; the area average below does the rest
    options.latLong = false;      // a 3:1 panorama still gets a thumbnail, and no note is wanted
    HdrLoadReport report;
    std::string error;
    const std::optional<HdrImage> image = loadHdri(path.toStdString(), &report, &error, options);
    if (!image || image->width <= 0 || image->height <= 0) {
        result.error = error.empty() ? path + QStringLiteral(": no pixels") : QString::fromStdString(error);
        return result;
    }
    const std::vector<glm::vec3> small = areaResample(*image, width, height);
    DisplaySettings display; // PBR Neutral, sRGB
    display.exposureEV = autoExposureEV(&small.front().x, (long long)small.size());
    result.image = QImage(width, height, QImage::Format_RGB888);
    for (int y = 0; y < height; ++y) {
        uchar* row = result.image.scanLine(y);
        for (int x = 0; x < width; ++x) {
            const glm::vec3 shown = tonemap::displayPixel(small[size_t(y) * size_t(width) + size_t(x)], display);
            for (int c = 0; c < 3; ++c)
                row[3 * x + c] = uchar(std::lround(std::clamp(shown[c], 0.0f, 1.0f) * 255.0f));
        }
    }
    return result;
}

HdriThumbnail loadOrMakeHdriThumbnail(const QString& path, const QString& cacheFolder, int width)
{
    const QString name = cacheFolder.isEmpty() ? QString() : hdriThumbnailCacheName(path, width);
    const QString cached = name.isEmpty() ? QString() : QDir(cacheFolder).filePath(name);
    if (!cached.isEmpty() && QFileInfo(cached).isFile()) {
        QImage image(cached);
        if (image.size() == QSize(width, std::max(1, width / 2))) {
            HdriThumbnail hit;
            hit.image = image.convertToFormat(QImage::Format_RGB888);
            hit.fromCache = true;
            return hit;
        }
    }
    HdriThumbnail made = makeHdriThumbnail(path, width);
    if (!made.image.isNull() && !cached.isEmpty() && QDir().mkpath(cacheFolder)) {
        const QImage image = made.image;
        replaceFileAtomically(cached.toStdString(), [&image](const std::filesystem::path& temp) {
            return image.save(QString::fromStdString(temp.string()), "PNG") ? std::string()
                                                                            : temp.string() + ": cannot write";
        });
    }
    return made;
}

QImage hdriPendingImage(int width)
{
    return tile(width, QColor(90, 90, 90), [](QPainter&, QRect) {});
}

QImage hdriBrokenImage(int width)
{
    // A dark tile with a red cross: "this file could not be read" (the tooltip says why).
    return tile(width, QColor(48, 48, 48), [](QPainter& p, QRect r) {
        const int side = std::min(r.width(), r.height()) / 3;
        const QRect mark(r.center().x() - side / 2, r.center().y() - side / 2, side, side);
        p.setPen(QPen(QColor(208, 64, 64), std::max(2, side / 6), Qt::SolidLine, Qt::RoundCap));
        p.drawLine(mark.topLeft(), mark.bottomRight());
        p.drawLine(mark.topRight(), mark.bottomLeft());
    });
}

} // namespace lookbench::editor
