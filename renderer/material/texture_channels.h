#pragma once
// The separate roughness, metallic and occlusion maps (TextureSlot::Roughness, Metallic, Occlusion):
// each reads one channel of its file, chosen by the artist, and lands in the ORM layout's channel for
// it (R occlusion, G roughness, B metallic) when the renderer packs them (material/orm_packing.h).

#include "material/material.h"

#include <optional>
#include <string>

namespace lookbench {

// Whether `slot` is one of the three single-channel maps packed into the ORM layout.
constexpr bool isOrmChannelSlot(TextureSlot slot)
{
    return slot == TextureSlot::Roughness || slot == TextureSlot::Metallic || slot == TextureSlot::Occlusion;
}

// The ORM channel (0 R occlusion, 1 G roughness, 2 B metallic) a separate map fills.
constexpr int ormChannelOf(TextureSlot slot)
{
    return slot == TextureSlot::Occlusion ? 0 : slot == TextureSlot::Roughness ? 1 : 2;
}

// "r", "g", "b", "a" (the JSON spelling) and back; nullopt for anything else.
inline const char* channelName(TextureChannel c)
{
    constexpr const char* names[] = {"r", "g", "b", "a"};
    return names[int(c)];
}

inline std::optional<TextureChannel> channelFromName(const std::string& name)
{
    for (int i = 0; i < 4; ++i)
        if (name == channelName(TextureChannel(i)) || (name.size() == 1 && name[0] == "RGBA"[i]))
            return TextureChannel(i);
    return std::nullopt;
}

} // namespace lookbench
