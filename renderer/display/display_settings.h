#pragma once
// How scene-linear pixels become display pixels (CONVENTIONS.md, "Display"):
// scene-linear -> exposure (2^EV) -> tonemapper -> display encoding.

#include <optional>
#include <string>
#include <string_view>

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

struct DisplaySettings {
    float exposureEV = 0.0f;
    Tonemapper tonemapper = Tonemapper::PbrNeutral;
    float whitePoint = 4.0f; // Reinhard extended
    DisplayEncoding encoding = DisplayEncoding::Srgb;
    float gamma = 2.2f;
    std::string ocioDisplay;
    std::string ocioView;
    std::string ocioLook;
    bool operator==(const DisplaySettings&) const = default;
};

// Command-line names: linear, reinhard, reinhard-extended, aces-narkowicz, aces-narkowicz-0.6,
// aces-hill, pbr-neutral, agx, hable.
std::string_view tonemapperName(Tonemapper t);
std::optional<Tonemapper> tonemapperFromName(std::string_view name);

} // namespace lookbench
