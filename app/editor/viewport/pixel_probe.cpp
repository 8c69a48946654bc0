#include "editor/viewport/pixel_probe.h"

#include "math/tonemap.h"

#include <cmath>
#include <limits>

namespace lookbench::editor {

ProbeReading probeReading(glm::vec3 sceneLinear, const DisplaySettings& display)
{
    ProbeReading r;
    r.sceneLinear = sceneLinear;
    r.luminance = tonemap::luminance(sceneLinear);
    const float exposed = r.luminance * tonemap::exposureScale(display.exposureEV);
    r.ev = exposed > 0.0f ? std::log2(exposed / 0.18f) : -std::numeric_limits<float>::infinity();
    r.displayedKnown = display.encoding != DisplayEncoding::Ocio;
    r.displayed = tonemap::displayPixel(sceneLinear, display);
    return r;
}

QString probeText(const ProbeReading& r, int x, int y)
{
    const auto number = [](float v) { return std::isfinite(v) ? QString::number(v, 'f', 4) : QString("-"); };
    QString text = QStringLiteral("x %1 y %2   linear %3 %4 %5   Y %6   EV %7")
                       .arg(x)
                       .arg(y)
                       .arg(number(r.sceneLinear.r), number(r.sceneLinear.g), number(r.sceneLinear.b),
                            number(r.luminance))
                       .arg(std::isfinite(r.ev) ? QString::asprintf("%+.2f", double(r.ev)) : QString("-inf"));
    if (!r.displayedKnown)
        return text + QStringLiteral("   display: OCIO view");
    const auto code = [](float v) { return int(std::lround(std::clamp(std::isnan(v) ? 0.0f : v, 0.0f, 1.0f) * 255.0f)); };
    return text + QStringLiteral("   display %1 %2 %3").arg(code(r.displayed.r)).arg(code(r.displayed.g)).arg(code(r.displayed.b));
}

ProbeOverlay::ProbeOverlay(QWidget* viewport) : QLabel(viewport)
{
    setObjectName("pixelProbe");
    setAttribute(Qt::WA_TransparentForMouseEvents);
    setStyleSheet("QLabel { background: rgba(0, 0, 0, 160); color: white; padding: 2px 6px; font-family: monospace; }");
    hide();
}

void ProbeOverlay::showReading(const QString& text)
{
    setText(text);
    adjustSize();
    move(4, parentWidget()->height() - height() - 4);
    show();
    raise();
}

} // namespace lookbench::editor
