#pragma once
// Integer box reduction of a lat-long image on the CPU, for the bake: a cube face of N texels reads
// the HDRI at a mip level chosen by footprint, and for a wide HDRI (8192 into a 256 cube: level 3)
// averaging on the CPU before the upload is far cheaper than uploading every pixel and having the
// driver build the levels, which llvmpipe does on one core (measured: docs/performance.md).

#include "image/hdr_image.h"

namespace lookbench {

// Reduces `image` by 2^levels in each direction to max(1, width >> levels) x max(1, height >> levels).
// Output texel x averages source columns [x * w / W, (x + 1) * w / W) (and likewise rows), so every
// source pixel counts once: for power-of-two sizes this is exactly the 2x2 box mip chain. levels <= 0
// returns a copy.
HdrImage boxDownsample(const HdrImage& image, int levels);

} // namespace lookbench
