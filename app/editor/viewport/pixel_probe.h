#pragma once
// The pixel probe: what the viewport shows under the cursor, as numbers. The scene-linear value is
// one texel of the renderer's HDR frame, read on demand (a timer after the cursor rests, never per
// mouse move); luminance, EV and the displayed value follow from it on the CPU through the display
// pass's reference (math/tonemap.h), so the probe costs one 1 x 1 read per reading. EV is stops
// above middle grey (0.18) after the exposure: the number the false-colour bands round.

#include "core/display_settings.h"

#include <glm/glm.hpp>

#include <QLabel>
#include <QString>

namespace lookbench::editor {

struct ProbeReading {
    glm::vec3 sceneLinear{0.0f};
    float luminance = 0.0f;   // Rec.709 Y of sceneLinear, before exposure
    float ev = 0.0f;          // log2(Y * 2^exposure / 0.18); -inf for black
    glm::vec3 displayed{0.0f}; // what the display pass writes, in 0..1
    bool displayedKnown = true; // false under an OCIO view (its CPU reference is OCIO's, not ours)
};

ProbeReading probeReading(glm::vec3 sceneLinear, const DisplaySettings& display);

// "x 120 y 80   linear 0.500 0.250 0.125   Y 0.2918   EV +0.70   display 188 137 99 (8-bit)".
QString probeText(const ProbeReading& reading, int x, int y);

// The probe's small overlay at the viewport's bottom-left corner: a child label that lets every
// mouse event through to the viewport.
class ProbeOverlay : public QLabel {
    Q_OBJECT
public:
    explicit ProbeOverlay(QWidget* viewport);
    void showReading(const QString& text);
};

} // namespace lookbench::editor
