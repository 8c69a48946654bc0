#pragma once
// Separate roughness, metallic and occlusion maps packed into the ORM layout the shader reads
// (R occlusion, G roughness, B metallic), on the CPU at texture load, so no permutation bit is needed.
// Each separate map gives one channel of its file (TextureRef::channel) and wins over the ORM map for
// its channel; a channel with neither is 1, so its factor alone decides. Inputs of different sizes are
// resampled bilinearly (texel centres, edges clamped) to the largest width and the largest height.

#include "material/material.h"

#include <string>
#include <vector>

namespace lookbench {

struct OrmInputs {
    TextureRef orm;       // the packed ORM map, may be empty
    TextureRef occlusion; // TextureSlot::Occlusion -> R
    TextureRef roughness; // TextureSlot::Roughness -> G
    TextureRef metallic;  // TextureSlot::Metallic -> B
    // Whether any separate map is named (otherwise the ORM map is used as it is, unpacked).
    bool hasSeparateMaps() const { return !occlusion.empty() || !roughness.empty() || !metallic.empty(); }
    bool empty() const { return orm.empty() && !hasSeparateMaps(); }
    // The cache key: every input's (colour space, path, channel).
    std::string key() const;
};

OrmInputs ormInputs(const Material& m);

struct PackedOrm {
    int width = 0, height = 0;
    std::vector<float> rgba;          // width * height * 4, row 0 = top of the files; A = 1
    // Every input was an 8-bit file read as stored and none was resampled: the values are 8-bit codes,
    // so an RGBA8 texture holds them exactly (and filters as the ORM map alone would).
    bool eightBit = true;
    std::vector<std::string> errors;  // inputs that could not be read ("<path>: <reason>"), left out
    std::vector<std::string> notes;   // what loading changed ("<path>: reduced ...", resampled sizes)
};

// Reads and packs the inputs (each side at most maxSide, as the GPU allows). An input that cannot be
// read is reported in errors and treated as absent; with no readable input the result is 0 x 0.
PackedOrm packOrm(const OrmInputs& inputs, int maxSide);

} // namespace lookbench
