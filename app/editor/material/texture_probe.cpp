#include "editor/material/texture_probe.h"

#include "editor/widgets/color_button.h"

#include "core/input_file.h"
#include "image/hdr_image.h" // kMaxImageSide, checkImagePixels
#include "image/rgba_reader.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <QFileInfo>

#include <algorithm>
#include <cmath>

namespace lookbench::editor {
namespace {

TextureProbe refuse(const QString& path, const QString& reason)
{
    TextureProbe probe;
    probe.error = QFileInfo(path).fileName() + ": " + reason;
    return probe;
}

bool isFloatFormat(OIIO::TypeDesc t)
{
    return t.basetype == OIIO::TypeDesc::FLOAT || t.basetype == OIIO::TypeDesc::HALF ||
           t.basetype == OIIO::TypeDesc::DOUBLE;
}
} // namespace

TextureProbe probeTexture(const QString& path, int thumbnailSize)
{
    if (const std::string why = checkInputFile(path.toStdString(), InputKind::Texture); !why.empty())
        return refuse(path, QString::fromStdString(why));
    auto input = OIIO::ImageInput::open(path.toStdString(), &unassociatedAlphaConfig());
    if (!input)
        return refuse(path, QObject::tr("not an image this build can read (%1)")
                                .arg(QString::fromStdString(OIIO::geterror()).trimmed()));
    const OIIO::ImageSpec spec = input->spec();
    input->close();
    if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0)
        return refuse(path, QObject::tr("the image is empty"));
    // The renderer's own limits: a texture beyond the GPU's size is reduced on load, not refused.
    if (spec.width > kMaxImageSide || spec.height > kMaxImageSide)
        return refuse(path, QObject::tr("%1 x %2 is larger than %3 on a side")
                                .arg(spec.width).arg(spec.height).arg(kMaxImageSide));
    if (const std::string why = checkImagePixels(spec.width, spec.height, kMaxWholeImagePixels, "a texture may have");
        !why.empty())
        return refuse(path, QString::fromStdString(why));

    OIIO::ImageBuf source(path.toStdString(), 0, 0, nullptr, &unassociatedAlphaConfig());
    if (!source.read(0, 0, true, OIIO::TypeDesc::FLOAT))
        return refuse(path, QObject::tr("cannot decode the pixels (%1)").arg(QString::fromStdString(source.geterror())));

    const float scale = float(thumbnailSize) / float(std::max(spec.width, spec.height));
    const int tw = std::max(1, int(std::lround(spec.width * std::min(scale, 1.0f))));
    const int th = std::max(1, int(std::lround(spec.height * std::min(scale, 1.0f))));
    OIIO::ImageBuf small = OIIO::ImageBufAlgo::resize(source, "box", 0, OIIO::ROI(0, tw, 0, th, 0, 1, 0, spec.nchannels));
    if (small.has_error())
        return refuse(path, QObject::tr("cannot make a thumbnail (%1)").arg(QString::fromStdString(small.geterror())));

    // Float files hold linear values: encode them for the screen. Integer files are shown as stored.
    const bool linear = isFloatFormat(spec.format);
    QImage thumb(tw, th, QImage::Format_RGB32);
    std::vector<float> px(size_t(spec.nchannels));
    for (int y = 0; y < th; ++y) {
        for (int x = 0; x < tw; ++x) {
            small.getpixel(x, y, px.data(), spec.nchannels);
            float rgb[3];
            for (int c = 0; c < 3; ++c) {
                const float v = px[size_t(std::min(c, spec.nchannels - 1))];
                const float finite = std::isfinite(v) ? v : 0.0f;
                rgb[c] = linear ? srgbEncode(finite) : std::clamp(finite, 0.0f, 1.0f);
            }
            thumb.setPixel(x, y, qRgb(int(rgb[0] * 255.0f + 0.5f), int(rgb[1] * 255.0f + 0.5f), int(rgb[2] * 255.0f + 0.5f)));
        }
    }

    TextureProbe probe;
    probe.ok = true;
    probe.width = spec.width;
    probe.height = spec.height;
    probe.channels = spec.nchannels;
    probe.thumbnail = thumb;
    return probe;
}

} // namespace lookbench::editor
