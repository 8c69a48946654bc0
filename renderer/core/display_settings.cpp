#include "core/display_settings.h"

#include <algorithm>

namespace lookbench {
namespace {
struct NamedTonemapper {
    Tonemapper tonemapper;
    std::string_view name;
};
constexpr NamedTonemapper kNames[] = {
    {Tonemapper::Linear, "linear"},
    {Tonemapper::Reinhard, "reinhard"},
    {Tonemapper::ReinhardExtended, "reinhard-extended"},
    {Tonemapper::AcesNarkowicz, "aces-narkowicz"},
    {Tonemapper::AcesNarkowiczPreExposed, "aces-narkowicz-0.6"},
    {Tonemapper::AcesHill, "aces-hill"},
    {Tonemapper::PbrNeutral, "pbr-neutral"},
    {Tonemapper::AgX, "agx"},
    {Tonemapper::Hable, "hable"},
};
} // namespace

std::string_view tonemapperName(Tonemapper t)
{
    for (const auto& n : kNames)
        if (n.tonemapper == t)
            return n.name;
    return "unknown";
}

std::optional<Tonemapper> tonemapperFromName(std::string_view name)
{
    for (const auto& n : kNames)
        if (n.name == name)
            return n.tonemapper;
    return std::nullopt;
}

const std::vector<Tonemapper>& allTonemappers()
{
    static const std::vector<Tonemapper> all = [] {
        std::vector<Tonemapper> v;
        for (const auto& n : kNames)
            v.push_back(n.tonemapper);
        return v;
    }();
    return all;
}

std::vector<DisplayPane> wipePanes(const DisplaySettings& left, const DisplaySettings& right, float divider)
{
    // NaN compares false both ways; treat it as the middle rather than produce empty panes.
    const float d = divider == divider ? std::clamp(divider, 0.0f, 1.0f) : 0.5f;
    return {DisplayPane{0.0f, d, 0.0f, 1.0f, left}, DisplayPane{d, 1.0f, 0.0f, 1.0f, right}};
}

std::vector<DisplayPane> quadPanes(const std::array<DisplaySettings, 4>& s)
{
    return {DisplayPane{0.0f, 0.5f, 0.5f, 1.0f, s[0]}, DisplayPane{0.5f, 1.0f, 0.5f, 1.0f, s[1]},
            DisplayPane{0.0f, 0.5f, 0.0f, 0.5f, s[2]}, DisplayPane{0.5f, 1.0f, 0.0f, 0.5f, s[3]}};
}

} // namespace lookbench
