#pragma once
// The built-in presets' texture generators: one deterministic function per preset, named as the
// preset's folder (resources/presets/<name>.json). Same name and size, same texels, every run.

#include "material/procedural/texture_set.h"

#include <optional>
#include <string>
#include <vector>

namespace lookbench::procedural {

// Names of every generator, in a fixed order.
const std::vector<std::string>& presetGeneratorNames();

// The maps of preset `name` at size x size texels (size a power of two >= 16), or nullopt for an
// unknown name. set.depth is the height amplitude the preset's parallaxScale uses.
std::optional<TextureSet> generatePresetTextures(const std::string& name, int size);

} // namespace lookbench::procedural
