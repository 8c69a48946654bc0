// Per-pixel, per-frame randomisation of a fixed low-discrepancy set (Cranley-Patterson rotation):
// every frame shifts the same Hammersley points by an independent uniform offset per pixel, so each
// frame is an unbiased estimate on its own and frames average like independent estimates.
// renderer/math/reference_sampling.h is the C++ twin, same function names.

// PCG hash (Jarzynski & Olano 2020, "Hash Functions for GPU Rendering").
uint pcgHash(uint v)
{
    uint state = v * 747796405u + 2891336453u;
    uint word = ((state >> ((state >> 28u) + 4u)) ^ state) * 277803737u;
    return (word >> 22u) ^ word;
}

// Uniform offset in [0, 1)^2; 24 bits each, exactly representable in fp32.
vec2 cranleyPattersonRotation(uvec2 pixel, uint frame)
{
    uint h = pcgHash(pixel.x + pcgHash(pixel.y + pcgHash(frame)));
    uint h2 = pcgHash(h ^ 0x9E3779B9u);
    return vec2(float(h >> 8u), float(h2 >> 8u)) * (1.0 / 16777216.0);
}
