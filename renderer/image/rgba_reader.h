#pragma once
// Reading an image file (or in-memory bytes) as RGBA texels at the depth it stores (8-bit, 16-bit or
// float), for material and glTF textures. Shared by both so they treat hostile files alike: colour is
// read unassociated (alpha never darkens it), an image wider or taller than the GPU's limit is
// box-reduced by an integer factor while it is read (a few rows at a time, never the whole file in
// memory), and NaN or Inf in a float file become 0 and are counted.

#include <OpenImageIO/imageio.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace lookbench {

struct RgbaImage {
    int width = 0, height = 0;         // as kept, after any reduction
    int fileWidth = 0, fileHeight = 0; // as stored in the file
    int fileChannels = 0;
    int bytesPerChannel = 1;           // 1 (8-bit), 2 (16-bit) or 4 (float)
    int reduction = 1;                 // the integer box factor applied; 1: as stored
    long long nonFiniteCount = 0;      // float channel values that were NaN or Inf, now 0
    std::vector<std::uint8_t> texels;  // width * height * 4 channels of bytesPerChannel, row 0 = top

    // Notes for the user about what was changed ("reduced 2x from 20000x100 to fit the GPU limit of
    // 16384", "set 3 NaN or Inf channel values to 0"), empty when nothing was.
    std::vector<std::string> notes(int maxSide) const;
};

// The open configuration that keeps colour as stored (OpenImageIO premultiplies alpha by default);
// for ImageBuf readers too.
const OIIO::ImageSpec& unassociatedAlphaConfig();

// Opens `path` for reading with unassociated alpha. Returns nullptr and sets *error (without the path)
// when OpenImageIO cannot open it.
std::unique_ptr<OIIO::ImageInput> openImageUnassociated(const std::string& path, std::string* error);

// Reads the first subimage of an open input. `maxSide` bounds the kept width and height (the factor
// is the smallest integer that fits both); `forceFloat` reads any depth as float. Returns "" or the
// reason (an image of no pixels, a side over kMaxImageSide, not enough memory, a read error).
std::string readRgba(OIIO::ImageInput& input, int maxSide, bool forceFloat, RgbaImage& out);

} // namespace lookbench
