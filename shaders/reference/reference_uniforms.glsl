// Per-frame data of the reference mode (UBO binding 3), std140; C++ mirror: ReferenceUniforms in
// renderer/render/reference_uniforms.h. Only REFERENCE_IBL programs and the reference passes read it.
layout(std140, binding = 3) uniform ReferenceUniforms {
    uvec4 uReference; // x: frame index (seeds the per-pixel rotation), y: samples per pixel this frame,
                      // z: face size N of the environment sampling distribution
};
