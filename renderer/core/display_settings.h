#pragma once
// How scene-linear pixels become display pixels (CONVENTIONS.md, "Display"):
// scene-linear -> exposure (2^EV) -> tonemapper -> display encoding.

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace lookbench {

enum class Tonemapper {
    Linear,           // clamp to [0, 1]
    Reinhard,         // x / (1 + x) per channel
    ReinhardExtended, // x (1 + x / w^2) / (1 + x), white point w
    AcesNarkowicz,    // Narkowicz 2015 fit, no hidden pre-scale
    AcesNarkowiczPreExposed, // the same with its customary 0.6 pre-exposure, as a named variant
    AcesHill,         // Stephen Hill's fitted RRT + ODT
    PbrNeutral,       // Khronos PBR Neutral
    AgX,              // Blender 4's default look (AgX base)
    Hable,            // Uncharted 2 filmic, white point 11.2
};

enum class DisplayEncoding {
    Srgb,  // IEC 61966-2-1 piecewise
    Gamma, // pure power 1/gamma
    Ocio,  // an OCIO display/view replaces tonemapper and encoding
};

// What a pane shows. FalseColour and Clipping give display colours directly (no encoding applied).
enum class DisplayView {
    Image,       // the tonemapped, encoded image
    FalseColour, // exposed luminance in stops around middle grey 0.18, one colour band per stop
    Clipping,    // the image, with pixels that encode to 255 in any channel magenta and to 0 in all blue
};

struct DisplaySettings {
    float exposureEV = 0.0f;
    Tonemapper tonemapper = Tonemapper::PbrNeutral;
    float whitePoint = 4.0f; // Reinhard extended
    DisplayEncoding encoding = DisplayEncoding::Srgb;
    float gamma = 2.2f;
    std::string ocioDisplay;
    std::string ocioView;
    std::string ocioLook;
    float ocioGamma = 1.0f; // extra display gamma after the OCIO view (ociodisplay's slider); 1 = none
    DisplayView view = DisplayView::Image;
    // false: stop before the display encoding, so the output holds the tonemapped linear values in
    // [0, 1] (what `lookbench tonemap OUT.exr` writes). An OCIO view's output is display-referred by
    // nature and is kept as the view made it.
    bool encode = true;
    bool operator==(const DisplaySettings&) const = default;
};

// One pane of a split view: target pixels with x in [x0, x1) and y in [y0, y1) (fractions of the
// target, y = 0 at the bottom as GL counts) show the HDR texel under them with `settings`. Panes are
// windows onto one image, not shrunken copies: a wipe shows the left part of the image with one look
// and the right part with another.
struct DisplayPane {
    float x0 = 0.0f, x1 = 1.0f;
    float y0 = 0.0f, y1 = 1.0f;
    DisplaySettings settings;
};

// Two panes split at `divider` (fraction of the width, clamped to [0, 1]): left, then right.
std::vector<DisplayPane> wipePanes(const DisplaySettings& left, const DisplaySettings& right, float divider);
// Four quarters in reading order: top-left, top-right, bottom-left, bottom-right.
std::vector<DisplayPane> quadPanes(const std::array<DisplaySettings, 4>& settings);

// Command-line names: linear, reinhard, reinhard-extended, aces-narkowicz, aces-narkowicz-0.6,
// aces-hill, pbr-neutral, agx, hable.
std::string_view tonemapperName(Tonemapper t);
std::optional<Tonemapper> tonemapperFromName(std::string_view name);
// Every tonemapper, in the order of the enum (for menus and tests).
const std::vector<Tonemapper>& allTonemappers();

} // namespace lookbench
