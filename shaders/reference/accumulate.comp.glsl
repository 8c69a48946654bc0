// Running mean of the reference frames: mean += (frame - mean) * weight, weight = this frame's
// samples / all samples so far (1 on the first frame, so whatever the target held is replaced).
layout(local_size_x = 8, local_size_y = 8) in;

layout(binding = 0) uniform sampler2D uFrame;           // the resolved HDR frame (RGBA16F)
layout(rgba32f, binding = 0) uniform image2D uMean;      // the accumulation (RGBA32F)
layout(location = 0) uniform float uWeight;
layout(location = 1) uniform ivec2 uMeanOffset; // where the frame's texel (0, 0) goes in the mean (a band of rows)

void main()
{
    ivec2 p = ivec2(gl_GlobalInvocationID.xy), q = p + uMeanOffset;
    if (any(greaterThanEqual(p, textureSize(uFrame, 0))) || any(lessThan(q, ivec2(0))) ||
        any(greaterThanEqual(q, imageSize(uMean))))
        return;
    vec4 frame = texelFetch(uFrame, p, 0);
    vec4 mean = uWeight >= 1.0 ? frame : imageLoad(uMean, q);
    imageStore(uMean, q, mean + (frame - mean) * uWeight);
}
